// Tokens of a pbrt-v4 scene file (https://pbrt.org/fileformat-v4): words (statement keywords and
// the bare booleans true/false), "strings", numbers and the brackets [ ]; `#` starts a comment to
// the end of the line. Every token keeps the file and line it came from, so each later error can
// name them. Errors (InputError "<file>:<line>: ..."): an unterminated string (pbrt strings end on
// the same line), a malformed number, a character that starts no token.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace candela {

struct PbrtLocation {
    std::shared_ptr<const std::string> file;  // shared by every token of the file
    int line = 0;

    std::string str() const {
        return (file ? *file : std::string("?")) + ":" + std::to_string(line);
    }
};

struct PbrtToken {
    enum class Kind { Word, String, Number, OpenBracket, CloseBracket };
    Kind kind = Kind::Word;
    std::string text;   // the word, or the string's contents with escapes resolved
    double number = 0;  // Kind::Number
    PbrtLocation loc;
};

std::vector<PbrtToken> tokenizePbrt(const std::string& text, const std::string& file);

}  // namespace candela
