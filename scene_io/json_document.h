// A JSON document that remembers the line of every value, so errors can say
// `scene.json:12: lights[2].intensity.unit: ...` (nlohmann::json keeps no positions).
// A small recursive-descent parser (RFC 8259) that builds nlohmann::json values and records, for
// every value, the line where it starts, keyed by its JSON pointer ("/lights/2/intensity/unit").
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace candela {

class JsonDocument {
  public:
    // Throws InputError "<source>:<line>: <message>" on a syntax error (and duplicate keys).
    static JsonDocument parse(const std::string& text, const std::string& source);

    const nlohmann::json& root() const { return root_; }
    const std::string& source() const { return source_; }
    // Line of the value at `pointer` ("" is the root); falls back to the nearest parent's line.
    int line(const std::string& pointer) const;

  private:
    nlohmann::json root_;
    std::string source_;
    std::map<std::string, int> lines_;
    friend class JsonParser;
};

}  // namespace candela
