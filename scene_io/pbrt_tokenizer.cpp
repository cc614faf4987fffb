#include "scene_io/pbrt_tokenizer.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "spectral/error.h"

namespace candela {

std::vector<PbrtToken> tokenizePbrt(const std::string& text, const std::string& file) {
    std::vector<PbrtToken> tokens;
    PbrtLocation loc{std::make_shared<const std::string>(file), 1};
    auto fail = [&](const std::string& what) { throw InputError(loc.str() + ": " + what); };
    size_t i = 0;
    const size_t n = text.size();
    while (i < n) {
        const char c = text[i];
        if (c == '\n') {
            ++loc.line;
            ++i;
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++i;
        } else if (c == '#') {
            while (i < n && text[i] != '\n') ++i;
        } else if (c == '[' || c == ']') {
            tokens.push_back(
                {c == '[' ? PbrtToken::Kind::OpenBracket : PbrtToken::Kind::CloseBracket,
                 std::string(1, c), 0, loc});
            ++i;
        } else if (c == '"') {
            PbrtToken t{PbrtToken::Kind::String, "", 0, loc};
            ++i;
            for (;;) {
                if (i >= n || text[i] == '\n')
                    fail("unterminated string (a string ends on its line)");
                char d = text[i++];
                if (d == '"') break;
                if (d == '\\') {
                    if (i >= n) fail("unterminated string");
                    const char e = text[i++];
                    switch (e) {
                        case 'n':
                            d = '\n';
                            break;
                        case 't':
                            d = '\t';
                            break;
                        case 'b':
                            d = '\b';
                            break;
                        case 'f':
                            d = '\f';
                            break;
                        case 'r':
                            d = '\r';
                            break;
                        case '\\':
                            d = '\\';
                            break;
                        case '\'':
                            d = '\'';
                            break;
                        case '"':
                            d = '"';
                            break;
                        default:
                            fail(std::string("unknown escape sequence \\") + e + " in a string");
                    }
                }
                t.text += d;
            }
            tokens.push_back(std::move(t));
        } else {
            // A word or a number: up to the next space, bracket, quote or comment.
            const size_t start = i;
            while (i < n && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '[' &&
                   text[i] != ']' && text[i] != '"' && text[i] != '#')
                ++i;
            const std::string word = text.substr(start, i - start);
            if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.') {
                char* end = nullptr;
                errno = 0;
                const double v = std::strtod(word.c_str(), &end);
                if (end != word.c_str() + word.size() || !std::isfinite(v) ||
                    word.find_first_of("xXnNiI") != std::string::npos)
                    fail("malformed number \"" + word + "\"");
                tokens.push_back({PbrtToken::Kind::Number, word, v, loc});
            } else {
                for (char w : word)
                    if (!std::isalnum(static_cast<unsigned char>(w)) && w != '_') {
                        // A control byte (a NUL cut the message short) is named by its code.
                        char code[8];
                        std::snprintf(code, sizeof code, "0x%02X", static_cast<unsigned char>(w));
                        fail(std::isprint(static_cast<unsigned char>(w))
                                 ? "unexpected character '" + std::string(1, w) + "' in \"" + word +
                                       "\""
                                 : std::string("unexpected byte ") + code + " (not pbrt-v4 text)");
                    }
                tokens.push_back({PbrtToken::Kind::Word, word, 0, loc});
            }
        }
    }
    return tokens;
}

}  // namespace candela
