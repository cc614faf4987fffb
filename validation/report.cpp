#include "validation/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "picture_io/atomic_file.h"
#include "spectral/error.h"
#include "validation/run.h"

namespace candela::validation {

namespace fs = std::filesystem;

namespace {

std::string escaped(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

std::string num(double v, const char* format = "%.7g") {
    if (!std::isfinite(v)) return "not a number";
    char b[48];
    std::snprintf(b, sizeof b, format, v);
    return b;
}

// JSON numbers must be finite; a NaN measurement is written as null.
nlohmann::json jnum(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json judgedJson(const Judged& j) {
    return {{"label", j.c.label},
            {"expected", jnum(j.c.expected)},
            {"measured", jnum(j.c.measured)},
            {"stderr", jnum(j.c.stderr_value)},
            {"window", jnum(j.window)},
            {"deviation_sigma", j.c.stderr_value > 0 ? jnum(j.deviation_sigma) : nlohmann::json()},
            {"deviation_percent", jnum(100 * j.deviation_relative)},
            {"passed", j.passed}};
}

// Groups in first-seen order.
std::vector<std::string> groupsOf(const ValidationRun& run) {
    std::vector<std::string> groups;
    for (const CaseResult& c : run.cases)
        if (std::find(groups.begin(), groups.end(), c.group) == groups.end())
            groups.push_back(c.group);
    return groups;
}

std::string summaryLine(const ValidationRun& run) {
    std::ostringstream s;
    s << (run.failed == 0 ? "PASS" : "FAIL") << ": " << run.passed << " of " << run.cases.size()
      << " cases pass" << (run.quick ? " (--quick)" : " (full run)") << " in " << num(run.seconds, "%.1f")
      << " s" << (run.threads > 0 ? ", " + std::to_string(run.threads) + " threads" : ", all cores");
    return s.str();
}

// Measured / expected of each case of a group, error bars of +-1 standard error, the grey band
// the acceptance window. The y range covers every bar and window.
void ratioPlot(std::ostream& h, const std::vector<const CaseResult*>& cases) {
    std::vector<const CaseResult*> shown;
    double span = 1e-9;
    for (const CaseResult* c : cases) {
        const Judged& s = c->summary;
        if (!c->error.empty() || s.c.expected == 0 || !std::isfinite(s.c.measured)) continue;
        shown.push_back(c);
        const double e = std::abs(s.c.expected);
        span = std::max({span, std::abs(s.c.measured / s.c.expected - 1) + s.c.stderr_value / e,
                         s.window / e});
    }
    if (shown.empty()) return;
    span *= 1.15;
    const int w = 760, ht = 220, left = 90, right = 20, top = 15, bottom = 30;
    const double dx = double(w - left - right) / shown.size();
    auto y = [&](double ratio) { return top + (ht - top - bottom) * (0.5 - (ratio - 1) / (2 * span)); };
    h << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << ht
      << "\" role=\"img\"><title>measured / expected per case</title>\n";
    for (double r : {1 - span / 1.15, 1.0, 1 + span / 1.15}) {
        h << "<line x1=\"" << left << "\" x2=\"" << w - right << "\" y1=\"" << y(r) << "\" y2=\""
          << y(r) << "\" stroke=\"#bbb\"/><text x=\"" << left - 4 << "\" y=\"" << y(r) + 4
          << "\" text-anchor=\"end\">" << num(r, "%.6g") << "</text>\n";
    }
    h << "<text x=\"" << left << "\" y=\"" << ht - 8 << "\">measured / expected, +-1 standard "
      << "error; grey: acceptance window</text>\n";
    for (size_t i = 0; i < shown.size(); ++i) {
        const Judged& s = shown[i]->summary;
        const double e = std::abs(s.c.expected), x = left + dx * (i + 0.5);
        const double ratio = s.c.measured / s.c.expected, err = s.c.stderr_value / e,
                     win = s.window / e;
        h << "<g><title>" << escaped(shown[i]->name) << ": " << num(ratio, "%.8g") << " +- "
          << num(err, "%.2g") << "</title><rect x=\"" << x - dx * 0.35 << "\" width=\"" << dx * 0.7
          << "\" y=\"" << y(1 + win) << "\" height=\"" << std::max(0.5, y(1 - win) - y(1 + win))
          << "\" fill=\"#ddd\"/><line x1=\"" << x << "\" x2=\"" << x << "\" y1=\"" << y(ratio + err)
          << "\" y2=\"" << y(ratio - err) << "\" stroke=\"#000\"/><circle cx=\"" << x
          << "\" cy=\"" << y(ratio) << "\" r=\"3\" fill=\"" << (s.passed ? "#2a7" : "#d22")
          << "\"/></g>\n";
    }
    h << "</svg>\n";
}

// Deviation of every point of a grid case in units of its acceptance window (|d| <= 1 passes).
void pointPlot(std::ostream& h, const CaseResult& c) {
    const int w = 760, ht = 180, left = 50, right = 20, top = 12, bottom = 28;
    double span = 1.0;
    for (const Judged& p : c.points)
        if (p.window > 0 && std::isfinite(p.c.measured))
            span = std::max(span, std::abs(p.c.measured - p.c.expected) / p.window);
    span *= 1.1;
    const double dx = double(w - left - right) / c.points.size();
    auto y = [&](double d) { return top + (ht - top - bottom) * (0.5 - d / (2 * span)); };
    h << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << ht
      << "\" role=\"img\"><title>" << escaped(c.name) << ": deviation per point</title>\n<rect x=\""
      << left << "\" width=\"" << w - left - right << "\" y=\"" << y(1) << "\" height=\""
      << y(-1) - y(1) << "\" fill=\"#eee\"/>\n";
    for (double d : {-1.0, 0.0, 1.0})
        h << "<text x=\"" << left - 4 << "\" y=\"" << y(d) + 4 << "\" text-anchor=\"end\">"
          << num(d, "%+g") << "</text>\n";
    h << "<text x=\"" << left << "\" y=\"" << ht - 8 << "\">" << c.points.size()
      << " points: (measured - expected) / acceptance window; grey: pass</text>\n";
    for (size_t i = 0; i < c.points.size(); ++i) {
        const Judged& p = c.points[i];
        const double d = p.window > 0 ? (p.c.measured - p.c.expected) / p.window : 0;
        h << "<circle cx=\"" << left + dx * (i + 0.5) << "\" cy=\""
          << y(std::isfinite(d) ? d : span) << "\" r=\"2.5\" fill=\""
          << (p.passed ? "#2a7" : "#d22") << "\"><title>" << escaped(p.c.label) << ": "
          << num(p.c.measured) << " vs " << num(p.c.expected) << "</title></circle>\n";
    }
    h << "</svg>\n";
}

void row(std::ostream& h, const CaseResult& c) {
    const Judged& s = c.summary;
    const std::string unit = c.unit.empty() ? "" : " " + c.unit;
    h << "<tr class=\"case " << (c.passed ? "pass" : "fail") << "\"><td class=\"l\">"
      << escaped(c.name) << "</td><td class=\"l\">" << escaped(c.source) << "</td>";
    if (!c.error.empty()) {
        h << "<td colspan=\"6\" class=\"l\">error: " << escaped(c.error) << "</td>";
    } else {
        h << "<td class=\"l\">" << escaped(s.c.label) << "</td><td>" << num(s.c.expected) << escaped(unit)
          << "</td><td>" << num(s.c.measured) << escaped(unit) << "</td><td>"
          << (s.c.stderr_value > 0 ? num(s.c.stderr_value, "%.3g") : std::string("0 (exact)"))
          << "</td><td>"
          << (s.c.stderr_value > 0 ? num(s.deviation_sigma, "%+.2f") : std::string("n/a"))
          << "</td><td>" << num(100 * s.deviation_relative, "%+.3g") << "</td>";
    }
    h << "<td class=\"l\">" << escaped(c.tolerance) << "</td><td class=\"v\">"
      << (c.passed ? "pass" : "FAIL") << "</td><td>" << num(c.seconds, "%.2f") << "</td></tr>\n";
}

}  // namespace

std::string reportJson(const ValidationRun& run) {
    nlohmann::json cases = nlohmann::json::array();
    for (const CaseResult& c : run.cases) {
        nlohmann::json j = {{"group", c.group},     {"name", c.name},
                            {"source", c.source},   {"tolerance", c.tolerance},
                            {"unit", c.unit},       {"passed", c.passed},
                            {"seconds", c.seconds}, {"points", nlohmann::json::array()}};
        if (!c.error.empty()) j["error"] = c.error;
        else j["summary"] = judgedJson(c.summary);
        for (const Judged& p : c.points) j["points"].push_back(judgedJson(p));
        cases.push_back(j);
    }
    const nlohmann::json doc = {{"schema", "candela-validate/1"},
                                {"quick", run.quick},
                                {"threads", run.threads},
                                {"seconds", run.seconds},
                                {"passed", run.passed},
                                {"failed", run.failed},
                                {"all_passed", run.failed == 0},
                                {"cases", cases}};
    return doc.dump(1) + "\n";
}

std::string reportHtml(const ValidationRun& run) {
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>candela "
         "validate: "
      << escaped(summaryLine(run)) << "</title>\n<style>body{font-family:sans-serif;margin:2em}"
      << "table{border-collapse:collapse;margin-bottom:1em}td,th{border:1px solid #ccc;"
      << "padding:2px 6px;text-align:right;font-size:13px}.l{text-align:left}"
      << "tr.fail td.v{color:#d22;font-weight:bold}tr.pass td.v{color:#2a7}"
      << "svg text{font-size:11px}</style></head><body>\n<h1>candela validate</h1>\n"
      << "<p id=\"summary\" class=\"" << (run.failed == 0 ? "pass" : "fail") << "\">"
      << escaped(summaryLine(run)) << "</p>\n<p>Each case compares Candela with an independent "
      << "value (closed form, CIE table or paper, cited per case). Deviation in sigma is "
      << "(measured - expected) / standard error; n/a where the computation is exact. Grid "
      << "cases show their worst point in the table and every point in a plot.</p>\n";
    for (const std::string& g : groupsOf(run)) {
        std::vector<const CaseResult*> cases;
        for (const CaseResult& c : run.cases)
            if (c.group == g) cases.push_back(&c);
        const long passed = std::count_if(cases.begin(), cases.end(),
                                          [](const CaseResult* c) { return c->passed; });
        h << "<h2 id=\"group-" << escaped(g) << "\">" << escaped(g) << ": " << passed << " of "
          << cases.size() << " pass</h2>\n<table class=\"group\"><tr><th class=\"l\">case</th>"
          << "<th class=\"l\">source of the expected value</th><th class=\"l\">compared</th>"
          << "<th>expected</th><th>measured</th><th>standard error</th><th>deviation "
          << "(sigma)</th><th>deviation (%)</th><th class=\"l\">tolerance</th><th>verdict</th>"
          << "<th>time (s)</th></tr>\n";
        for (const CaseResult* c : cases) row(h, *c);
        h << "</table>\n";
        ratioPlot(h, cases);
        for (const CaseResult* c : cases)
            if (c->points.size() >= 3) {
                h << "<h3>" << escaped(c->name) << "</h3>\n";
                pointPlot(h, *c);
            }
    }
    h << "</body></html>\n";
    return h.str();
}

void writeReport(const ValidationRun& run, const fs::path& dir) {
    AtomicFile json(dir / "report.json"), html(dir / "report.html");
    for (const auto& [path, text] :
         {std::pair{json.tempPath(), reportJson(run)}, std::pair{html.tempPath(), reportHtml(run)}}) {
        std::ofstream out(path, std::ios::binary);
        out << text;
        out.close();
        if (!out) throw IoError(path.string() + ": cannot write");
    }
    json.commit();
    html.commit();
}

}  // namespace candela::validation
