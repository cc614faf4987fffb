#include "scene_io/scene_context.h"

#include <cmath>
#include <filesystem>

#include "spectral/error.h"

namespace candela {

void SceneContext::fail(const JsonLoc& at, const std::string& message) const {
    throw InputError(where(at) + ": " + message);
}

std::string SceneContext::where(const JsonLoc& at) const {
    return doc_.location(at.pointer) + ": " +
           (at.path.empty() ? std::string("(top level)") : at.path);
}

void SceneContext::checkKeys(const nlohmann::json& obj, const JsonLoc& at,
                             std::initializer_list<const char*> allowed) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        bool ok = false;
        for (const char* a : allowed) ok = ok || it.key() == a;
        if (!ok) {
            std::string list;
            for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
            fail(at.key(it.key()), "unknown key (allowed here: " + list + ")");
        }
    }
}

const nlohmann::json& SceneContext::object(const nlohmann::json& v, const JsonLoc& at) const {
    if (!v.is_object()) fail(at, "expected an object {...}");
    return v;
}

const nlohmann::json* SceneContext::find(const nlohmann::json& obj, const char* key) const {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
}

const nlohmann::json& SceneContext::require(const nlohmann::json& obj, const JsonLoc& at,
                                            const char* key) const {
    auto it = obj.find(key);
    if (it == obj.end()) fail(at.key(key), "missing required key");
    return *it;
}

double SceneContext::number(const nlohmann::json& v, const JsonLoc& at) const {
    if (!v.is_number()) fail(at, "expected a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(at, "expected a finite number");
    return d;
}

double SceneContext::positive(const nlohmann::json& v, const JsonLoc& at) const {
    const double d = number(v, at);
    if (!(d > 0)) fail(at, "must be positive, got " + v.dump());
    return d;
}

int SceneContext::integer(const nlohmann::json& v, const JsonLoc& at, int min_value,
                          int max_value) const {
    if (!v.is_number_integer() &&
        !(v.is_number_float() && std::floor(v.get<double>()) == v.get<double>()))
        fail(at, "expected an integer");
    const double d = v.get<double>();
    if (!(d >= min_value && d <= max_value))
        fail(at,
             "must be in [" + std::to_string(min_value) + ", " + std::to_string(max_value) +
                 "], got " +
                 // 1e400 parses as infinity, which v.dump() would print as null.
                 (std::isfinite(d) ? v.dump() : std::string("a number beyond a double's range")));
    return static_cast<int>(d);
}

bool SceneContext::boolean(const nlohmann::json& v, const JsonLoc& at) const {
    if (!v.is_boolean()) fail(at, "expected true or false");
    return v.get<bool>();
}

std::string SceneContext::string(const nlohmann::json& v, const JsonLoc& at) const {
    if (!v.is_string()) fail(at, "expected a string");
    return v.get<std::string>();
}

int SceneContext::choice(const nlohmann::json& v, const JsonLoc& at, const char* what,
                         std::initializer_list<const char*> names) const {
    const std::string s = string(v, at);
    int i = 0;
    std::string known;
    for (const char* name : names) {
        if (s == name) return i;
        known += std::string(known.empty() ? "\"" : ", \"") + name + "\"";
        ++i;
    }
    fail(at, "unknown " + std::string(what) + " \"" + s + "\" (known: " + known + ")");
}

Vec3 SceneContext::vec3(const nlohmann::json& v, const JsonLoc& at) const {
    if (!v.is_array() || v.size() != 3) fail(at, "expected an array of three numbers [x, y, z]");
    return {number(v[0], at.index(0)), number(v[1], at.index(1)), number(v[2], at.index(2))};
}

Vec3 SceneContext::direction(const nlohmann::json& v, const JsonLoc& at) const {
    const Vec3 d = vec3(v, at);
    if (length(d) == 0) fail(at, "direction must not be zero");
    return normalize(d);
}

std::string SceneContext::filePath(const nlohmann::json& v, const JsonLoc& at) const {
    const std::string name = string(v, at);
    // An empty name would resolve to the scene's own folder ("is a folder, not an image file").
    if (name.empty()) fail(at, "an empty file name");
    return resolvePath(name);
}

std::string SceneContext::resolvePath(const std::string& p) const {
    std::filesystem::path path(p);
    if (path.is_absolute()) return p;
    return (std::filesystem::path(dir_) / path).lexically_normal().string();
}

}  // namespace candela
