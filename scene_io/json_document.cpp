#include "scene_io/json_document.h"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>

#include "spectral/error.h"

namespace candela {

class JsonParser {
  public:
    JsonParser(const std::string& text, JsonDocument& doc) : s_(text), doc_(doc) {}

    void run() {
        skipSpace();
        doc_.root_ = value("");
        skipSpace();
        if (pos_ != s_.size()) fail("unexpected text after the JSON value");
    }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(doc_.source_ + ":" + std::to_string(line_) +
                         ": JSON syntax error: " + what);
    }
    void skipSpace() {
        while (pos_ < s_.size()) {
            const char c = s_[pos_];
            if (c == '\n') ++line_;
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
                ++pos_;
            else
                break;
        }
    }
    char peek() const { return pos_ < s_.size() ? s_[pos_] : '\0'; }
    void expect(char c) {
        if (peek() != c)
            fail(
                std::string("expected '") + c + "'" +
                (pos_ < s_.size() ? std::string(" before '") + s_[pos_] + "'" : " at end of file"));
        ++pos_;
    }
    static std::string escapePointer(const std::string& key) {
        std::string r;
        for (char c : key) {
            if (c == '~')
                r += "~0";
            else if (c == '/')
                r += "~1";
            else
                r += c;
        }
        return r;
    }

    // Deeper nesting is refused: the parser recurses once per level, and some 20 000 levels
    // overflowed the stack (a crash instead of exit 2). A scene nests about 6 deep.
    static constexpr int kMaxDepth = 512;

    nlohmann::json value(const std::string& pointer) {
        skipSpace();
        doc_.lines_[pointer] = line_;
        const char c = peek();
        if ((c == '{' || c == '[') && ++depth_ > kMaxDepth)
            fail("arrays and objects nested deeper than " + std::to_string(kMaxDepth) + " levels");
        if (c == '{') {
            nlohmann::json v = object(pointer);
            --depth_;
            return v;
        }
        if (c == '[') {
            nlohmann::json v = array(pointer);
            --depth_;
            return v;
        }
        if (c == '"') return string();
        if (c == 't') return literal("true", true);
        if (c == 'f') return literal("false", false);
        if (c == 'n') return literal("null", nullptr);
        if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) return number();
        if (pos_ >= s_.size()) fail("unexpected end of file");
        if (!std::isprint(static_cast<unsigned char>(c))) {
            char code[8];
            std::snprintf(code, sizeof code, "0x%02X", static_cast<unsigned char>(c));
            fail(std::string("unexpected byte ") + code + " (not JSON text)");
        }
        fail(std::string("unexpected character '") + c + "'");
    }

    nlohmann::json literal(const char* word, nlohmann::json v) {
        const std::string w(word);
        if (s_.compare(pos_, w.size(), w) != 0) fail("invalid literal");
        pos_ += w.size();
        return v;
    }

    nlohmann::json number() {
        const size_t start = pos_;
        if (peek() == '-') ++pos_;
        bool is_float = false;
        while (pos_ < s_.size()) {
            const char c = s_[pos_];
            if (std::isdigit(static_cast<unsigned char>(c)))
                ++pos_;
            else if (c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-')
                is_float = true, ++pos_;
            else
                break;
        }
        const std::string text = s_.substr(start, pos_ - start);
        char* end = nullptr;
        if (!is_float) {
            // Beyond a long long, strtoll saturates (18446744073709551615 read as 2^63 - 1 and
            // was reported so): such integers are kept as the double nearest them.
            errno = 0;
            const long long v = std::strtoll(text.c_str(), &end, 10);
            if (end == text.c_str() + text.size() && text != "-" && errno != ERANGE) return v;
        }
        const double d = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size())
            fail("invalid number '" + text + "'");
        return d;
    }

    std::string string() {
        expect('"');
        std::string out;
        while (true) {
            if (pos_ >= s_.size()) fail("unterminated string");
            const char c = s_[pos_++];
            if (c == '"') break;
            if (c == '\n') fail("newline inside a string");
            if (c != '\\') {
                out += c;
                continue;
            }
            if (pos_ >= s_.size()) fail("unterminated string");
            const char e = s_[pos_++];
            switch (e) {
                case '"':
                    out += '"';
                    break;
                case '\\':
                    out += '\\';
                    break;
                case '/':
                    out += '/';
                    break;
                case 'b':
                    out += '\b';
                    break;
                case 'f':
                    out += '\f';
                    break;
                case 'n':
                    out += '\n';
                    break;
                case 'r':
                    out += '\r';
                    break;
                case 't':
                    out += '\t';
                    break;
                case 'u': {
                    if (pos_ + 4 > s_.size()) fail("bad \\u escape");
                    unsigned cp = std::strtoul(s_.substr(pos_, 4).c_str(), nullptr, 16);
                    pos_ += 4;
                    // UTF-8 encode (surrogate pairs are not combined; scene files are ASCII keys).
                    if (cp < 0x80)
                        out += static_cast<char>(cp);
                    else if (cp < 0x800)
                        out += static_cast<char>(0xC0 | (cp >> 6)),
                            out += static_cast<char>(0x80 | (cp & 0x3F));
                    else
                        out += static_cast<char>(0xE0 | (cp >> 12)),
                            out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F)),
                            out += static_cast<char>(0x80 | (cp & 0x3F));
                    break;
                }
                default:
                    fail(std::string("bad escape '\\") + e + "'");
            }
        }
        return out;
    }

    nlohmann::json object(const std::string& pointer) {
        expect('{');
        nlohmann::json obj = nlohmann::json::object();
        skipSpace();
        if (peek() == '}') {
            ++pos_;
            return obj;
        }
        while (true) {
            skipSpace();
            if (peek() != '"') fail("expected a key in quotes");
            const int key_line = line_;
            const std::string key = string();
            if (obj.contains(key)) {
                line_ = key_line;
                fail("duplicate key \"" + key + "\"");
            }
            skipSpace();
            expect(':');
            obj[key] = value(pointer + "/" + escapePointer(key));
            skipSpace();
            if (peek() == ',') {
                ++pos_;
                continue;
            }
            expect('}');
            return obj;
        }
    }

    nlohmann::json array(const std::string& pointer) {
        expect('[');
        nlohmann::json arr = nlohmann::json::array();
        skipSpace();
        if (peek() == ']') {
            ++pos_;
            return arr;
        }
        while (true) {
            arr.push_back(value(pointer + "/" + std::to_string(arr.size())));
            skipSpace();
            if (peek() == ',') {
                ++pos_;
                continue;
            }
            expect(']');
            return arr;
        }
    }

    const std::string& s_;
    JsonDocument& doc_;
    size_t pos_ = 0;
    int line_ = 1;
    int depth_ = 0;  // arrays and objects open around pos_
};

JsonDocument JsonDocument::parse(const std::string& text, const std::string& source) {
    JsonDocument doc;
    doc.source_ = source;
    JsonParser(text, doc).run();
    return doc;
}

JsonDocument JsonDocument::fromValue(nlohmann::json root, const std::string& source,
                                     const std::map<std::string, JsonSourceLine>& locations) {
    JsonDocument doc;
    doc.source_ = source;
    doc.root_ = std::move(root);
    for (const auto& [pointer, where] : locations) {
        doc.lines_[pointer] = where.line;
        doc.sources_[pointer] = where.source;
    }
    return doc;
}

std::string JsonDocument::location(const std::string& pointer) const {
    std::string p = pointer;
    while (true) {
        if (auto it = lines_.find(p); it != lines_.end()) {
            auto s = sources_.find(p);
            return (s == sources_.end() ? source_ : s->second) + ":" + std::to_string(it->second);
        }
        if (p.empty()) return source_ + ":1";
        p = p.substr(0, p.rfind('/'));
    }
}

bool JsonDocument::locates(const std::string& message) const {
    if (message.rfind(source_ + ":", 0) == 0) return true;
    for (const auto& [pointer, source] : sources_)
        if (message.rfind(source + ":", 0) == 0) return true;
    return false;
}

int JsonDocument::line(const std::string& pointer) const {
    std::string p = pointer;
    while (true) {
        if (auto it = lines_.find(p); it != lines_.end()) return it->second;
        if (p.empty()) return 1;
        p = p.substr(0, p.rfind('/'));
    }
}

}  // namespace candela
