// A JSON document that remembers the line of every value, so errors can say
// `scene.json:12: lights[2].intensity.unit: ...` (nlohmann::json keeps no positions).
// A small recursive-descent parser (RFC 8259) that builds nlohmann::json values and records, for
// every value, the line where it starts, keyed by its JSON pointer ("/lights/2/intensity/unit").
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace candela {

// Where a value came from when the document was built from a json value (a converted pbrt-v4
// scene: each value cites the statement that produced it).
struct JsonSourceLine {
    std::string source;
    int line = 1;
};

class JsonDocument {
  public:
    // Throws InputError "<source>:<line>: <message>" on a syntax error (and duplicate keys).
    static JsonDocument parse(const std::string& text, const std::string& source);

    // A document built from a json value, each pointer's origin given by `locations` (values
    // without an entry take their nearest parent's; `source` line 1 when none has one).
    static JsonDocument fromValue(nlohmann::json root, const std::string& source,
                                  const std::map<std::string, JsonSourceLine>& locations);

    const nlohmann::json& root() const { return root_; }
    const std::string& source() const { return source_; }
    // Line of the value at `pointer` ("" is the root); falls back to the nearest parent's line.
    int line(const std::string& pointer) const;
    // "<source>:<line>" of the value at `pointer`, with the same fallback.
    std::string location(const std::string& pointer) const;
    // Whether an error message already starts with one of this document's sources and a colon
    // (so it names a file and line and needs no second prefix).
    bool locates(const std::string& message) const;

  private:
    nlohmann::json root_;
    std::string source_;
    std::map<std::string, int> lines_;
    std::map<std::string, std::string> sources_;  // fromValue: pointer -> source
    friend class JsonParser;
};

}  // namespace candela
