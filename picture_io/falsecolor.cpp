#include "picture_io/falsecolor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "picture_io/picture_text.h"
#include "spectral/error.h"

namespace candela {
namespace {

// viridis at t = 0, 1/8, ..., 1 (matplotlib's _viridis_data, rounded to 8 bits).
constexpr std::uint8_t kViridis[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},
                                         {44, 113, 142}, {33, 144, 141}, {39, 173, 129},
                                         {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};

struct Canvas {
    Rgb8Image& img;
    void set(int x, int y, const std::uint8_t c[3]) {
        if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
        std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3];
        p[0] = c[0], p[1] = c[1], p[2] = c[2];
    }
    void rect(int x0, int y0, int w, int h, const std::uint8_t c[3]) {
        for (int y = y0; y < y0 + h; ++y)
            for (int x = x0; x < x0 + w; ++x) set(x, y, c);
    }
};

std::string label(double v) {
    char buf[32];
    if (v == 0)
        std::snprintf(buf, sizeof buf, "0");
    else if (std::abs(v) >= 1e-3 && std::abs(v) < 1e5)
        std::snprintf(buf, sizeof buf, "%.5g", v);  // 10000, not 1e+04
    else
        std::snprintf(buf, sizeof buf, "%.1e", v);
    return buf;
}

}  // namespace

void falseColorAt(double t, std::uint8_t rgb[3]) {
    t = std::clamp(t, 0.0, 1.0) * 8.0;
    const int i = std::min(7, static_cast<int>(t));
    const double f = t - i;
    for (int c = 0; c < 3; ++c)
        rgb[c] = static_cast<std::uint8_t>(
            std::lround(kViridis[i][c] * (1 - f) + kViridis[i + 1][c] * f));
}

Rgb8Image renderFalseColor(const std::vector<float>& values, int width, int height,
                           const FalseColorOptions& o) {
    const bool log_scale = o.scale == FalseColorScale::Log;
    double vmax = o.max;
    if (vmax <= 0) {
        vmax = 0;
        for (float v : values)
            if (std::isfinite(v)) vmax = std::max(vmax, static_cast<double>(v));
        if (vmax <= 0) vmax = 1;  // an all-dark picture still gets a legend
    }
    const double vmin = o.min > 0 ? o.min : (log_scale ? vmax * 1e-4 : 0.0);
    if (!(vmax > vmin)) throw InputError("falsecolor: --max must exceed the scale's minimum");
    auto position = [&](double v) {  // 0 at vmin, 1 at vmax
        if (log_scale)
            return (std::log10(std::max(v, vmin)) - std::log10(vmin)) /
                   (std::log10(vmax) - std::log10(vmin));
        return (v - vmin) / (vmax - vmin);
    };

    // Ticks: decades (log) or five even steps (linear), plus the ends when decades are sparse.
    std::vector<double> ticks;
    if (log_scale) {
        for (int k = static_cast<int>(std::ceil(std::log10(vmin) - 1e-9));
             k <= std::floor(std::log10(vmax) + 1e-9); ++k)
            ticks.push_back(std::pow(10.0, k));
        if (ticks.size() < 2) ticks = {vmin, vmax};
    } else {
        for (int k = 0; k <= 4; ++k) ticks.push_back(vmin + (vmax - vmin) * k / 4.0);
    }
    std::vector<std::string> labels;
    for (double t : ticks) labels.push_back(label(t));

    // Type size in proportion to the map: 1/24 of its height, at least 12 px (DejaVu Sans's
    // digits are then 9 px tall); the bar, margins and ticks scale with it.
    const int em = std::max(12, height / 24);
    const TextFont font(o.font_path.empty() ? legendFontPath() : o.font_path, em);
    const int margin = em / 2, bar_w = em, tick_w = std::max(3, em / 4),
              tick_h = std::max(1, em / 12), gap = std::max(2, em / 6);
    const TextBox unit_box = font.box(o.unit);
    const TextBox digits = font.box("0123456789");
    const int label_x = bar_w + tick_w + gap;  // a label's pen, right of the legend's left edge
    int legend_inner_w = unit_box.width();
    for (const std::string& l : labels)
        legend_inner_w = std::max(legend_inner_w, label_x + font.box(l).right);
    Rgb8Image img;
    img.width = width + margin + legend_inner_w + margin;
    img.height = std::max(height, 25 * em / 2);  // room for the unit and five labels
    img.rgb.assign(static_cast<std::size_t>(img.width) * img.height * 3, 40);
    Canvas canvas{img};

    static constexpr std::uint8_t kBlack[3] = {0, 0, 0}, kWhite[3] = {235, 235, 235};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float v = values[static_cast<std::size_t>(y) * width + x];
            std::uint8_t c[3];
            if (!std::isfinite(v) || v < 0)
                std::copy(kBlack, kBlack + 3, c);
            else
                falseColorAt(position(v), c);
            canvas.set(x, y, c);
        }

    // The unit's ink starts at the legend's top-left margin; the bar below it leaves half a
    // digit's height at each end for the labels centred on the end ticks.
    const int x0 = width + margin;
    const int unit_baseline = margin - unit_box.top;
    font.draw(img, x0 - unit_box.left, unit_baseline, o.unit, kWhite);
    const int half_digit = (digits.height() + 1) / 2;
    const int bar_top = unit_baseline + unit_box.bottom + margin + half_digit;
    const int bar_bottom = img.height - 1 - margin - half_digit;
    for (int y = bar_top; y <= bar_bottom; ++y) {
        std::uint8_t c[3];
        falseColorAt(1.0 - double(y - bar_top) / (bar_bottom - bar_top), c);
        canvas.rect(x0, y, bar_w, 1, c);
    }
    for (std::size_t k = 0; k < ticks.size(); ++k) {
        const int y =
            bar_bottom - static_cast<int>(std::lround(position(ticks[k]) * (bar_bottom - bar_top)));
        canvas.rect(x0 + bar_w, y - tick_h / 2, tick_w, tick_h, kWhite);
        // The digits' ink centred on the tick.
        const int baseline = y - (digits.top + digits.bottom) / 2;
        font.draw(img, x0 + label_x, baseline, labels[k], kWhite);
    }
    return img;
}

}  // namespace candela
