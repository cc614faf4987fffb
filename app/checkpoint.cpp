#include "app/checkpoint.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "picture_io/atomic_file.h"
#include "spectral/error.h"

namespace candela {
namespace {

constexpr const char* kMagic = "candela-checkpoint";
constexpr int kFormatVersion = 3;  // 2: 16-bit bin counts instead of float weights; 3: counts
                                   // drawn again unless the scene disperses (none stored)

// 64-bit FNV-1a over 8-byte words (then the tail bytes): fast enough for gigabyte sums, and any
// changed, missing or extra byte changes it. Streaming: the same bytes in any number of add()
// calls give the same value.
class Hash64 {
  public:
    void add(const char* data, size_t n) {
        size_t i = 0;
        while (pending_size_ > 0 && pending_size_ < 8 && i < n) pending_[pending_size_++] = data[i++];
        if (pending_size_ == 8) word(pending_), pending_size_ = 0;
        for (; i + 8 <= n; i += 8) word(data + i);
        for (; i < n; ++i) pending_[pending_size_++] = data[i];
    }
    uint64_t value() const {
        uint64_t h = h_;
        for (size_t i = 0; i < pending_size_; ++i)
            h = (h ^ static_cast<unsigned char>(pending_[i])) * 0x100000001b3ull;
        return h;
    }

  private:
    void word(const char* p) {
        uint64_t w;
        std::memcpy(&w, p, 8);
        h_ = (h_ ^ w) * 0x100000001b3ull;
        h_ ^= h_ >> 29;
    }
    uint64_t h_ = 0xcbf29ce484222325ull;
    char pending_[8];
    size_t pending_size_ = 0;
};

std::string hex(uint64_t v) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

std::string headerText(const Checkpoint& c) {
    std::ostringstream h;
    h << kMagic << " " << kFormatVersion << "\n";
    for (const auto& [k, v] : c.identity) h << k << " " << v << "\n";
    h << "pass " << c.pass << "\n";
    h << "passes " << c.passes << "\n";
    h << "camera_bytes " << c.camera_sums.size() << "\n";
    h << "sensor_bytes " << c.sensor_sums.size() << "\n";
    h << "end\n";
    return h.str();
}

}  // namespace

std::string textHash(const std::string& text) {
    Hash64 h;
    h.add(text.data(), text.size());
    return hex(h.value());
}

std::string fileHash(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw IoError(path + ": cannot read");
    // In pieces: the inputs hashed include textures of gigabytes.
    Hash64 h;
    std::vector<char> piece(size_t(1) << 20);
    while (f) {
        f.read(piece.data(), static_cast<std::streamsize>(piece.size()));
        h.add(piece.data(), static_cast<size_t>(f.gcount()));
    }
    return hex(h.value());
}

void writeCheckpoint(const std::string& path, const Checkpoint& c) {
    AtomicFile out(path);
    errno = 0;  // the reason a failed write leaves, not an older one
    {
        std::ofstream f(out.tempPath(), std::ios::binary);
        const std::string header = headerText(c);
        Hash64 h;
        h.add(header.data(), header.size());
        h.add(c.camera_sums.data(), c.camera_sums.size());
        h.add(c.sensor_sums.data(), c.sensor_sums.size());
        const uint64_t digest = h.value();
        f.write(header.data(), static_cast<std::streamsize>(header.size()));
        f.write(c.camera_sums.data(), static_cast<std::streamsize>(c.camera_sums.size()));
        f.write(c.sensor_sums.data(), static_cast<std::streamsize>(c.sensor_sums.size()));
        f.write(reinterpret_cast<const char*>(&digest), sizeof digest);
        f.flush();
        if (!f)
            throw IoError(path + ": cannot write the checkpoint" +
                          (errno ? std::string(": ") + std::strerror(errno) : std::string()));
    }
    out.commit();
}

Checkpoint readCheckpoint(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(path + ": is a folder, not a checkpoint");
    if (!std::filesystem::exists(path, ec) && !ec) throw InputError(path + ": no such checkpoint");
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError(path + ": cannot read the checkpoint");
    auto refuse = [&](const std::string& why) { throw InputError(path + ": " + why); };
    f.seekg(0, std::ios::end);
    const uint64_t file_bytes = static_cast<uint64_t>(f.tellg());
    f.seekg(0);
    // The text header, up to and including "end\n" (at most 64 KiB), is read line by line; the
    // sums are then read straight into their buffers (a checkpoint can be gigabytes).
    std::string header_text, line;
    bool ended = false;
    while (header_text.size() < (64u << 10) && std::getline(f, line)) {
        header_text += line + "\n";
        if (line == "end") {
            ended = true;
            break;
        }
    }
    if (header_text.compare(0, std::strlen(kMagic), kMagic) != 0 || !ended)
        refuse("not a Candela checkpoint");
    std::istringstream header(header_text);
    std::string magic;
    int version = 0;
    header >> magic >> version;
    if (version != kFormatVersion)
        refuse("a checkpoint of format version " + std::to_string(version) + " (written by "
               "another version of Candela); this one reads version " +
               std::to_string(kFormatVersion));
    Checkpoint c;
    uint64_t camera_bytes = 0, sensor_bytes = 0;
    std::getline(header, line);
    while (std::getline(header, line) && line != "end") {
        const size_t space = line.find(' ');
        if (space == std::string::npos) refuse("damaged header line '" + line + "'");
        const std::string key = line.substr(0, space), value = line.substr(space + 1);
        try {
            if (key == "pass")
                c.pass = std::stoi(value);
            else if (key == "passes")
                c.passes = std::stoi(value);
            else if (key == "camera_bytes")
                camera_bytes = std::stoull(value);
            else if (key == "sensor_bytes")
                sensor_bytes = std::stoull(value);
            else
                c.identity[key] = value;
        } catch (const std::exception&) {
            refuse("damaged header line '" + line + "'");
        }
    }
    const uint64_t promised = header_text.size() + camera_bytes + sensor_bytes + sizeof(uint64_t);
    if (camera_bytes > file_bytes || sensor_bytes > file_bytes || file_bytes != promised)
        refuse("truncated or damaged: " + std::to_string(file_bytes) +
               " bytes where the header promises " + std::to_string(promised));
    c.camera_sums.resize(camera_bytes);
    c.sensor_sums.resize(sensor_bytes);
    uint64_t digest = 0;
    f.read(c.camera_sums.data(), static_cast<std::streamsize>(camera_bytes));
    f.read(c.sensor_sums.data(), static_cast<std::streamsize>(sensor_bytes));
    f.read(reinterpret_cast<char*>(&digest), sizeof digest);
    if (!f) refuse("truncated: the file ended while reading it");
    Hash64 h;
    h.add(header_text.data(), header_text.size());
    h.add(c.camera_sums.data(), c.camera_sums.size());
    h.add(c.sensor_sums.data(), c.sensor_sums.size());
    if (digest != h.value()) refuse("damaged: its contents do not match their hash");
    if (c.passes < 1 || c.pass < 0 || c.pass > c.passes) refuse("damaged: pass out of range");
    return c;
}

void checkSameRun(const std::string& path, const Checkpoint& c,
                  const std::map<std::string, std::string>& run) {
    // The most telling difference first: version, scene, what is rendered, then the options.
    std::vector<std::string> order = {"candela_version", "scene_hash", "input_files", "spp", "seed",
                                      "camera",          "sensors"};
    for (const auto& entry : run)
        if (std::find(order.begin(), order.end(), entry.first) == order.end())
            order.push_back(entry.first);
    for (const std::string& key : order) {
        if (!run.count(key)) continue;
        const std::string& value = run.at(key);
        const auto it = c.identity.find(key);
        const std::string theirs = it == c.identity.end() ? "(none)" : it->second;
        if (theirs == value) continue;
        if (key == "scene_hash") {
            // Name what else differs, if anything does: "another scene" alone hid that the
            // camera had been resized.
            std::string also;
            for (const auto& [k, v] : run) {
                const auto t = c.identity.find(k);
                if (k != key && t != c.identity.end() && t->second != v) {
                    also = "; among what changed: " + k + " " + t->second + " then, " + v + " now";
                    break;
                }
            }
            throw InputError(path +
                             ": the checkpoint is of another scene (or the scene file "
                             "changed since): scene hash " +
                             theirs + " in the checkpoint, " + value + " now" + also);
        }
        if (key == "input_files")
            throw InputError(path +
                             ": the files the scene reads (meshes, textures, IES or "
                             "spectrum files) changed since the checkpoint: " +
                             theirs + " then, " + value + " now");
        if (key == "candela_version")
            throw InputError(path + ": the checkpoint was written by Candela " + theirs +
                             ", this is " + value);
        throw InputError(path + ": the checkpoint is of other options: " + key + " " + theirs +
                         " in the checkpoint, " + value + " in this run");
    }
    for (const auto& [key, value] : c.identity)
        if (!run.count(key))
            throw InputError(path + ": the checkpoint is of other options: it has " + key + " " +
                             value + ", this run has none");
}

}  // namespace candela
