#include "apps/lucent/svgplot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace lucent::cli {

std::string svgEscape(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += c;
        }
    }
    return out;
}

namespace {

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

/// Tick text: plain decimals where they stay short, else "1e-05" style.
std::string tickText(double v) {
    char buf[32];
    double a = std::fabs(v);
    if (a >= 1e-3 && a < 1e5) std::snprintf(buf, sizeof buf, "%g", v);
    else std::snprintf(buf, sizeof buf, "%.0e", v);
    return buf;
}

struct LogAxis {
    double lo = 0.0, hi = 1.0;  // log10 of the ends

    /// Spans the positive values with a margin; a single value gets a decade around it.
    static LogAxis fit(const std::vector<double>& values) {
        double mn = std::numeric_limits<double>::infinity(), mx = -mn;
        for (double v : values)
            if (std::isfinite(v) && v > 0.0) {
                mn = std::min(mn, v);
                mx = std::max(mx, v);
            }
        LogAxis a;
        if (!std::isfinite(mn)) return a;  // nothing to show: 1 .. 10
        a.lo = std::log10(mn);
        a.hi = std::log10(mx);
        double pad = std::max(0.08 * (a.hi - a.lo), 0.0);
        if (a.hi - a.lo < 0.3) pad = 0.5 * (1.0 - (a.hi - a.lo));
        a.lo -= pad;
        a.hi += pad;
        return a;
    }

    double frac(double v) const { return (std::log10(v) - lo) / (hi - lo); }

    /// Decades, refined with 2 and 5 (then every digit) until at least three ticks fall
    /// inside, so a narrow range still gets readable labels.
    std::vector<double> ticks() const {
        const std::vector<std::vector<int>> steps = {{1}, {1, 2, 5}, {1, 2, 3, 4, 5, 6, 7, 8, 9}};
        std::vector<double> out;
        for (auto& mult : steps) {
            out.clear();
            for (int e = int(std::floor(lo)); e <= int(std::ceil(hi)); ++e)
                for (int m : mult) {
                    double v = m * std::pow(10.0, e);
                    double l = std::log10(v);
                    if (l >= lo - 1e-9 && l <= hi + 1e-9) out.push_back(v);
                }
            if (out.size() >= 3) break;
        }
        return out;
    }
};

const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
                         "#e377c2", "#17becf"};

}  // namespace

std::string LogLogPlot::render() const {
    const double left = 84, right = 150, top = 52, bottom = 62;
    const double pw = width - left - right, ph = height - top - bottom;

    std::vector<double> xs, ys;
    for (auto& s : series)
        for (auto& p : s.points) {
            xs.push_back(p.x);
            ys.push_back(p.y);
        }
    LogAxis ax = LogAxis::fit(xs), ay = LogAxis::fit(ys);
    auto px = [&](double v) { return left + std::clamp(ax.frac(v), 0.0, 1.0) * pw; };
    auto py = [&](double v) { return top + ph - std::clamp(ay.frac(v), 0.0, 1.0) * ph; };

    std::string o;
    o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) +
         "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) +
         " " + std::to_string(height) + "\" font-family=\"sans-serif\">\n";
    o += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    o += "<text x=\"" + num(width / 2.0) + "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">" +
         svgEscape(title) + "</text>\n";
    if (!subtitle.empty())
        o += "<text x=\"" + num(width / 2.0) + "\" y=\"42\" text-anchor=\"middle\" font-size=\"11\" fill=\"#555\">" +
             svgEscape(subtitle) + "</text>\n";

    // Grid and tick labels.
    o += "<g stroke=\"#e0e0e0\" stroke-width=\"1\">\n";
    for (double t : ax.ticks())
        o += "<line x1=\"" + num(px(t)) + "\" y1=\"" + num(top) + "\" x2=\"" + num(px(t)) +
             "\" y2=\"" + num(top + ph) + "\"/>\n";
    for (double t : ay.ticks())
        o += "<line x1=\"" + num(left) + "\" y1=\"" + num(py(t)) + "\" x2=\"" + num(left + pw) +
             "\" y2=\"" + num(py(t)) + "\"/>\n";
    o += "</g>\n<g font-size=\"11\" fill=\"#333\">\n";
    for (double t : ax.ticks())
        o += "<text x=\"" + num(px(t)) + "\" y=\"" + num(top + ph + 16) +
             "\" text-anchor=\"middle\">" + tickText(t) + "</text>\n";
    for (double t : ay.ticks())
        o += "<text x=\"" + num(left - 6) + "\" y=\"" + num(py(t) + 4) +
             "\" text-anchor=\"end\">" + tickText(t) + "</text>\n";
    o += "</g>\n";
    o += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(pw) +
         "\" height=\"" + num(ph) + "\" fill=\"none\" stroke=\"#333\"/>\n";
    o += "<text x=\"" + num(left + pw / 2) + "\" y=\"" + num(height - 16.0) +
         "\" text-anchor=\"middle\" font-size=\"13\">" + svgEscape(xLabel) + "</text>\n";
    o += "<text transform=\"translate(20 " + num(top + ph / 2) +
         ") rotate(-90)\" text-anchor=\"middle\" font-size=\"13\">" + svgEscape(yLabel) +
         "</text>\n";

    // Points with their labels.
    for (std::size_t si = 0; si < series.size(); ++si) {
        const char* color = kColors[si % (sizeof kColors / sizeof *kColors)];
        o += "<g fill=\"" + std::string(color) + "\" font-size=\"11\">\n";
        for (auto& p : series[si].points) {
            if (std::isnan(p.x) || std::isnan(p.y)) continue;
            bool onFloor = !(p.x > 0.0 && std::isfinite(p.x) && p.y > 0.0 && std::isfinite(p.y));
            double x = p.x > 0.0 && std::isfinite(p.x) ? px(p.x) : left;
            double y = p.y > 0.0 && std::isfinite(p.y) ? py(p.y) : top + ph;
            if (onFloor)
                o += "<circle cx=\"" + num(x) + "\" cy=\"" + num(y) +
                     "\" r=\"4\" fill=\"white\" stroke=\"" + color + "\" stroke-width=\"1.5\"/>\n";
            else
                o += "<circle cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"4\"/>\n";
            o += "<text x=\"" + num(x + 7) + "\" y=\"" + num(y - 6) + "\">" + svgEscape(p.label) +
                 "</text>\n";
        }
        o += "</g>\n";
    }

    if (series.size() > 1) {
        double ly = top + 8;
        for (std::size_t si = 0; si < series.size(); ++si, ly += 18) {
            const char* color = kColors[si % (sizeof kColors / sizeof *kColors)];
            o += "<circle cx=\"" + num(left + pw + 16) + "\" cy=\"" + num(ly) + "\" r=\"4\" fill=\"" +
                 color + "\"/>\n";
            o += "<text x=\"" + num(left + pw + 26) + "\" y=\"" + num(ly + 4) +
                 "\" font-size=\"11\">" + svgEscape(series[si].name) + "</text>\n";
        }
    }
    o += "</svg>\n";
    return o;
}

}  // namespace lucent::cli
