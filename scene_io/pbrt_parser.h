// Statements of a pbrt-v4 scene file and their parameter lists ("type name" value), with
// `Include` and `Import` expanded in place (a path relative to the including file, or else to the
// main file's folder as pbrt-v4 resolves it). Every statement and parameter keeps its file and
// line. Syntax errors are InputErrors "<file>:<line>: ...": an unknown statement keyword, a
// missing or malformed argument, an unterminated bracket, a parameter declaration that is not
// "type name", values of the wrong kind for their type (numbers for float, strings for string,
// true/false for bool, whole numbers for integer), a count that is not a multiple of the type's
// size (point3 takes 3 numbers each), an Include cycle or a file that cannot be read.
#pragma once

#include <string>
#include <vector>

#include "scene_io/pbrt_tokenizer.h"

namespace candela {

struct PbrtParam {
    std::string type;  // as declared: float, integer, bool, string, texture, point3, rgb, ...
    std::string name;
    PbrtLocation loc;
    std::vector<double> numbers;
    std::vector<std::string> strings;
    std::vector<bool> bools;
};

struct PbrtStatement {
    std::string keyword;  // Shape, LookAt, AttributeBegin, ...
    PbrtLocation loc;
    std::vector<std::string> strings;  // positional strings (Shape "sphere", Texture "a" "b" "c")
    std::vector<double> numbers;       // positional numbers (LookAt, Translate, Transform)
    std::vector<PbrtParam> params;
};

std::vector<PbrtStatement> parsePbrtFile(const std::string& path);
// From text (tests); `source` names it, relative Include paths resolve against `dir`.
std::vector<PbrtStatement> parsePbrtText(const std::string& text, const std::string& source,
                                         const std::string& dir);

}  // namespace candela
