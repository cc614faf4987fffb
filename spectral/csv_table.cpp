#include "spectral/csv_table.h"

#include <cctype>
#include <charconv>
#include <cstdlib>

#include "spectral/error.h"

namespace candela {
namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    const bool has_comma = line.find(',') != std::string_view::npos;
    size_t i = 0;
    while (i <= line.size()) {
        size_t j = i;
        if (has_comma) {
            j = line.find(',', i);
            if (j == std::string_view::npos) j = line.size();
            fields.push_back(trim(line.substr(i, j - i)));
            i = j + 1;
        } else {
            while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
            if (i >= line.size()) break;
            j = i;
            while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
            fields.push_back(line.substr(i, j - i));
            i = j;
        }
    }
    return fields;
}

bool parseNumber(std::string_view s, double& out) {
    if (s.empty()) return false;
    std::string tmp(s);
    char* end = nullptr;
    out = std::strtod(tmp.c_str(), &end);
    return end == tmp.c_str() + tmp.size();
}

// Whether a field starts as a number does ("400", "-1.5", ".5", "400;1"), so a first line made of
// such fields is data, bad or not, and never taken for a header of column names.
bool startsLikeNumber(std::string_view s) {
    auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
    size_t i = 0;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (i < s.size() && s[i] == '.') ++i;
    return i < s.size() && digit(s[i]);
}

}  // namespace

size_t CsvTable::column(std::string_view name, const std::string& source) const {
    for (size_t i = 0; i < column_names.size(); ++i)
        if (column_names[i] == name) return i;
    throw InputError(source + ": no column named '" + std::string(name) + "'");
}

CsvTable parseCsv(std::string_view text, const std::string& source) {
    CsvTable table;
    int line_no = 0;
    size_t pos = 0;
    bool first_content = true;
    while (pos < text.size()) {
        size_t end = text.find('\n', pos);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        ++line_no;
        if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        line = trim(line);
        if (line.empty()) continue;
        auto fields = splitFields(line);
        std::vector<double> values(fields.size());
        bool numeric = true;
        for (size_t i = 0; i < fields.size(); ++i)
            numeric = numeric && parseNumber(fields[i], values[i]);
        if (first_content) {
            first_content = false;
            // A header names its columns ("nm, 3000K" too); a first field that starts like a
            // number ("400;1", "400, x") begins a data row, bad or not.
            if (!numeric && !fields.empty() && !startsLikeNumber(fields[0])) {  // header row
                for (auto f : fields) table.column_names.emplace_back(f);
                table.columns.resize(fields.size());
                continue;
            }
            table.columns.resize(fields.size());
        }
        if (!numeric && line.find(';') != std::string_view::npos)
            throw InputError(source + ":" + std::to_string(line_no) + ": not a number in '" +
                             std::string(line) +
                             "' (columns are separated by commas or spaces, not semicolons)");
        if (fields.size() != table.columns.size())
            throw InputError(source + ":" + std::to_string(line_no) + ": expected " +
                             std::to_string(table.columns.size()) + " fields, found " +
                             std::to_string(fields.size()));
        if (!numeric)
            throw InputError(source + ":" + std::to_string(line_no) + ": not a number in '" +
                             std::string(line) + "'");
        for (size_t i = 0; i < values.size(); ++i) table.columns[i].push_back(values[i]);
        table.row_line.push_back(line_no);
    }
    return table;
}

}  // namespace candela
