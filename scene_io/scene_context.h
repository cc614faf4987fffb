// Shared helpers for reading a scene file: where a value is (JSON pointer for its line, and the
// key path users read, e.g. `lights[2].intensity.unit`) and typed accessors that throw
// InputError "<file>:<line>: <key path>: <message>".
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/vec3.h"
#include "scene_io/json_document.h"

namespace candela {

struct JsonLoc {
    std::string pointer;  // "/lights/2/intensity"
    std::string path;     // "lights[2].intensity"

    // JSON pointer segments escape '~' and '/' (RFC 6901), as JsonDocument records them.
    JsonLoc key(const std::string& k) const {
        std::string segment;
        for (char c : k) segment += c == '~' ? "~0" : (c == '/' ? "~1" : std::string(1, c));
        return {pointer + "/" + segment, path.empty() ? k : path + "." + k};
    }
    JsonLoc index(size_t i) const {
        return {pointer + "/" + std::to_string(i), path + "[" + std::to_string(i) + "]"};
    }
};

class SceneContext {
  public:
    SceneContext(const JsonDocument& doc, std::string scene_dir)
        : doc_(doc), dir_(std::move(scene_dir)) {}

    [[noreturn]] void fail(const JsonLoc& at, const std::string& message) const;
    // "file:line: key.path", the prefix of fail's messages, for messages raised later.
    std::string where(const JsonLoc& at) const;

    // Unknown keys are errors (SPEC.md section 3).
    void checkKeys(const nlohmann::json& obj, const JsonLoc& at,
                   std::initializer_list<const char*> allowed) const;
    const nlohmann::json& object(const nlohmann::json& v, const JsonLoc& at) const;
    const nlohmann::json* find(const nlohmann::json& obj, const char* key) const;
    const nlohmann::json& require(const nlohmann::json& obj, const JsonLoc& at,
                                  const char* key) const;

    double number(const nlohmann::json& v, const JsonLoc& at) const;
    double positive(const nlohmann::json& v, const JsonLoc& at) const;
    int integer(const nlohmann::json& v, const JsonLoc& at, int min_value, int max_value) const;
    bool boolean(const nlohmann::json& v, const JsonLoc& at) const;
    std::string string(const nlohmann::json& v, const JsonLoc& at) const;
    // The index of the string among `names`; else fails with 'unknown <what> "x" (known: "a",
    // "b")'.
    int choice(const nlohmann::json& v, const JsonLoc& at, const char* what,
               std::initializer_list<const char*> names) const;
    Vec3 vec3(const nlohmann::json& v, const JsonLoc& at) const;
    Vec3 direction(const nlohmann::json& v, const JsonLoc& at) const;  // non-zero, normalised

    // A path in the scene file resolved against the scene's folder.
    std::string resolvePath(const std::string& p) const;
    // The file a string value names (not empty), resolved against the scene's folder.
    std::string filePath(const nlohmann::json& v, const JsonLoc& at) const;
    const JsonDocument& doc() const { return doc_; }

  private:
    const JsonDocument& doc_;
    std::string dir_;
};

}  // namespace candela
