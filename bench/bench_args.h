// Command-line values of the bench programs: a number must be the whole argument and in range, an
// option must have its value and be known, else the program stops with one message naming the
// option (exit 2) instead of running with atoi's silent 0.
#pragma once

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace candela::bench {

[[noreturn]] inline void badArgument(const std::string& option, const std::string& why) {
    std::fprintf(stderr, "%s: %s\n", option.c_str(), why.c_str());
    std::exit(2);
}

// The value after the option at argv[i]; i moves onto it. The next option is not a value.
inline std::string valueOf(int argc, char** argv, int& i) {
    if (i + 1 >= argc || std::string(argv[i + 1]).rfind("--", 0) == 0)
        badArgument(argv[i], "needs a value");
    return argv[++i];
}

// Digits only after an optional '-' (strtol and strtod would also take leading blanks and '+').
inline bool plainNumber(const std::string& value) {
    return !value.empty() &&
           (std::isdigit(static_cast<unsigned char>(value[0])) ||
            (value[0] == '-' && value.size() > 1 &&
             (std::isdigit(static_cast<unsigned char>(value[1])) || value[1] == '.')) ||
            value[0] == '.');
}

inline int intArg(const std::string& option, const std::string& value, int min = 1) {
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(value.c_str(), &end, 10);
    if (!plainNumber(value) || *end != '\0' || errno == ERANGE || v < min ||
        v > std::numeric_limits<int>::max())
        badArgument(option, "'" + value + "' is not a whole number >= " + std::to_string(min));
    return static_cast<int>(v);
}

inline double positiveArg(const std::string& option, const std::string& value) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (!plainNumber(value) || *end != '\0' || errno == ERANGE || !(v > 0))
        badArgument(option, "'" + value + "' is not a positive number");
    return v;
}

// A comma-separated list of whole numbers >= min.
inline std::vector<int> intListArg(const std::string& option, const std::string& value,
                                   int min = 1) {
    std::vector<int> out;
    std::stringstream in(value);
    for (std::string item; std::getline(in, item, ',');) out.push_back(intArg(option, item, min));
    if (out.empty() || value.back() == ',')
        badArgument(option, "'" + value + "' is not a list of numbers");
    return out;
}

}  // namespace candela::bench
