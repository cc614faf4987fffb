// The module's image reader (picture_io/image_file.h says what it reads and how).
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <string>

#include "oiio_module/oiio_entries.h"

namespace candela {
namespace {

// Errors here are messages for the caller (picture_io/image_file.cpp throws them as InputError).
struct ReadError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

int channelNamed(const OIIO::ImageSpec& spec, const char* name) {
    const auto& names = spec.channelnames;
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// OpenImageIO's messages, one per line as its readers queue them ("Read error: hit end of
// file\nPNG read error: ...\nPNG library error"), joined into the one line Candela reports.
std::string oneLine(std::string message) {
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
        message.pop_back();
    for (std::size_t at = message.find('\n'); at != std::string::npos; at = message.find('\n', at))
        message.replace(at, 1, "; ");
    return message;
}

std::string joined(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

ImageFile readImage(const std::string& path, OIIO::Filesystem::IOProxy* proxy) {
    // Colour as stored beside an alpha channel (PNG, TIFF), not premultiplied by OIIO.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<OIIO::ImageInput> in;
    if (!proxy) {
        in = OIIO::ImageInput::open(path, &config);
    } else {
        // From memory: the reader chosen by the name's extension, told to read from the proxy.
        in = OIIO::ImageInput::create(path, false, &config, proxy);
        OIIO::ImageSpec spec;
        if (in &&
            !(in->supports("ioproxy") && in->set_ioproxy(proxy) && in->open(path, spec, config)))
            throw ReadError(path + ": not an image OpenImageIO can read from memory: " +
                            oneLine(in->geterror()));
    }
    if (!in)
        throw ReadError(path + ": not an image OpenImageIO can read: " + oneLine(OIIO::geterror()));
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.deep) throw ReadError(path + ": deep images are not supported");
    if (spec.depth > 1) throw ReadError(path + ": volume images are not supported");
    // Uncompressed formats (PFM, PNM) hold at least a byte a sample (PFM four): a header that
    // claims more than the file holds is refused before its pixels are allocated (a 26-byte PFM
    // claiming 12000 x 12000 took 4 GB and 16 s to fail).
    if (!proxy && std::string(in->format_name()) == "pnm") {
        std::error_code ec;
        const auto file_bytes = std::filesystem::file_size(path, ec);
        // Bits per sample as stored: a binary PBM (P4) holds a bit a pixel, rows byte-padded.
        // (OpenImageIO 2.4's PNM reader stores it as a float, which get_int_attribute does not
        // read.)
        const OIIO::ParamValue* bits_attribute = spec.find_attribute("oiio:BitsPerSample");
        const double stored_bits = bits_attribute ? bits_attribute->get_float() : 0.0;
        const double bits = stored_bits >= 1 ? stored_bits : spec.format.size() * 8.0;
        const double row_bytes =
            std::ceil(static_cast<double>(spec.width) * spec.nchannels * bits / 8.0);
        const double needed = row_bytes * spec.height;
        if (!ec && needed > static_cast<double>(file_bytes))
            throw ReadError(path + ": truncated: its header claims " + std::to_string(spec.width) +
                            " x " + std::to_string(spec.height) + " pixels of " +
                            std::to_string(spec.nchannels) + " channels, more than its " +
                            std::to_string(file_bytes) + " bytes hold");
    }

    ImageFile img;
    img.width = spec.width, img.height = spec.height;
    img.format = in->format_name();
    img.sample_type = spec.format.c_str();
    img.color_space = spec.get_string_attribute("oiio:ColorSpace");
    img.channel_names = spec.channelnames;
    for (const OIIO::ParamValue& p : spec.extra_attribs)
        img.attributes[p.name().string()] = p.get_string();
    if (const OIIO::ParamValue* c = spec.find_attribute("chromaticities")) {
        // Any count and numeric type, so a malformed attribute reaches the check that names it.
        std::vector<double>& values = img.chromaticities.emplace();
        const OIIO::TypeDesc t = c->type();
        const bool numeric =
            t.basetype != OIIO::TypeDesc::STRING && t.basetype != OIIO::TypeDesc::PTR &&
            t.basetype != OIIO::TypeDesc::UNKNOWN && t.basetype != OIIO::TypeDesc::NONE;
        if (numeric) {
            const int count = static_cast<int>(t.basevalues()) * c->nvalues();
            for (int i = 0; i < count; ++i) values.push_back(c->get_float_indexed(i));
        }
    }

    // Which file channel feeds R, G, B and A (-1: alpha absent, 1).
    const int n = spec.nchannels;
    const int alpha = spec.alpha_channel >= 0 ? spec.alpha_channel : channelNamed(spec, "A");
    int r = channelNamed(spec, "R"), g = channelNamed(spec, "G"), b = channelNamed(spec, "B");
    if (r < 0 || g < 0 || b < 0) {
        const int colour_channels = n - (alpha >= 0 ? 1 : 0);
        const int y = channelNamed(spec, "Y");
        if (y >= 0)
            r = g = b = y;
        else if (colour_channels == 1)
            r = g = b = (alpha == 0 ? 1 : 0);
        else
            throw ReadError(path + ": no R, G, B (or single grey) channels; the file has " +
                            joined(spec.channelnames));
    }

    // The header's size, not the machine, decides these two buffers: a size no allocation can
    // give is the file's fault.
    std::vector<float> file_pixels;
    try {
        file_pixels.resize(static_cast<std::size_t>(img.width) * img.height * n);
        img.rgba.resize(static_cast<std::size_t>(img.width) * img.height * 4);
    } catch (const std::bad_alloc&) {
        throw ReadError(path + ": " + std::to_string(img.width) + " x " +
                        std::to_string(img.height) + " pixels of " + std::to_string(n) +
                        " channels: too large to read into memory");
    }
    if (!in->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, file_pixels.data())) {
        std::string why = oneLine(in->geterror());
        if (why.empty()) why = "OpenImageIO gave no reason (a truncated file?)";
        throw ReadError(path + ": cannot read the pixels: " + why);
    }
    // A reader that filled in what it could not read (a truncated JPEG comes back grey below
    // the cut, read_image true) leaves its complaint: a damaged file is bad input, not a texture.
    // Only a file cut short is refused: readers also queue warnings about data they could read
    // ("Corrupt JPEG data: 2 extraneous bytes before marker", common in cameras' JPEGs).
    if (const std::string damage = in->geterror();
        damage.find("Premature end of") != std::string::npos ||
        damage.find("hit end of file") != std::string::npos)
        throw ReadError(path + ": damaged image: " + oneLine(damage));
    in->close();
    for (std::size_t p = 0; p < static_cast<std::size_t>(img.width) * img.height; ++p) {
        const float* src = &file_pixels[p * n];
        float* dst = &img.rgba[p * 4];
        dst[0] = src[r], dst[1] = src[g], dst[2] = src[b];
        dst[3] = alpha >= 0 ? src[alpha] : 1.0f;
    }
    return img;
}

}  // namespace

std::string oiioReadImage(const std::string& path, const std::vector<unsigned char>* bytes,
                          ImageFile* out) {
    try {
        if (!bytes) {
            *out = readImage(path, nullptr);
        } else {
            OIIO::Filesystem::IOMemReader reader(bytes->data(), bytes->size());
            *out = readImage(path, &reader);
        }
        return "";
    } catch (const ReadError& e) {
        // The file's own fault, a message naming it. Anything else (out of memory, say) is not
        // bad input: it propagates as itself, as it did before the reader moved into the module.
        return e.what();
    }
}

}  // namespace candela
