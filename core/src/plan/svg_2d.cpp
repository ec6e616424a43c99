// A picture of a 2D one-step or multi-step plan: the initial placement with a velocity arrow
// per moving part, and snapshots along the motion. People would rather look at this than read
// coordinates.
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "tsep/query.hpp"

namespace tsep {

namespace {

const char* kPalette[] = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f",
                          "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#86bcb6"};

struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void add(double x, double y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
};

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

}  // namespace

std::string plan_svg_2d(const Assembly& a, const QueryResult& r) {
  const int k = static_cast<int>(a.parts.size());
  // Cumulative offsets after each step; snapshots are taken part-way through the motion so
  // that the parts are visibly displaced but still near each other.
  std::vector<std::vector<std::array<double, 2>>> frames;
  std::vector<std::array<double, 2>> off(k, {0.0, 0.0});
  frames.push_back(off);
  Box base;
  for (const Part& p : a.parts) {
    for (const Polygon2& g : p.regions) {
      for (const Vec2& v : g.outer) base.add(v.x, v.y);
    }
  }
  const double size = std::max({base.x1 - base.x0, base.y1 - base.y0, 1e-9});
  for (const PlanStep& s : r.plan.steps) {
    double longest = 0.0;
    for (const Move& m : s.moves) {
      longest = std::max(longest, std::hypot(m.translation[0], m.translation[1]));
    }
    // The last step runs to infinity in principle: show it at about half the assembly size.
    const bool last = &s == &r.plan.steps.back();
    const double f = last && longest > 0.0 ? std::min(1.0, 0.5 * size / longest) : 1.0;
    for (const Move& m : s.moves) {
      off[m.part][0] += f * m.translation[0];
      off[m.part][1] += f * m.translation[1];
    }
    frames.push_back(off);
  }
  // Every frame side by side, in one coordinate system per panel.
  Box all;
  for (const auto& fr : frames) {
    for (int i = 0; i < k; ++i) {
      for (const Polygon2& g : a.parts[i].regions) {
        for (const Vec2& v : g.outer) all.add(v.x + fr[i][0], v.y + fr[i][1]);
      }
    }
  }
  const double w = all.x1 - all.x0, h = all.y1 - all.y0;
  const double margin = 0.08 * std::max(w, h) + 1e-9;
  const double panel_w = w + 2 * margin, panel_h = h + 2 * margin;
  const double scale = 360.0 / std::max(panel_w, panel_h);
  const int n = static_cast<int>(frames.size());
  std::ostringstream o;
  o.precision(10);
  const double W = n * panel_w * scale, H = panel_h * scale + 40;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" viewBox=\"0 0 " << W << ' ' << H << "\" font-family=\"sans-serif\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" "
       "markerHeight=\"7\" orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 L0,10 z\" "
       "fill=\"black\"/></marker></defs>\n";
  auto X = [&](int panel, double x) { return (panel * panel_w + (x - all.x0) + margin) * scale; };
  auto Y = [&](double y) { return 30 + (all.y1 - y + margin) * scale; };
  for (int f = 0; f < n; ++f) {
    o << "<text x=\"" << X(f, all.x0) << "\" y=\"18\" font-size=\"13\">"
      << (f == 0 ? "initial placement"
                 : (f == n - 1 ? "moving apart" : "after step " + std::to_string(f)))
      << "</text>\n";
    for (int i = 0; i < k; ++i) {
      const Part& p = a.parts[i];
      const std::string color = p.fixed ? "#bab0ac" : kPalette[i % 10];
      std::ostringstream d;
      d.precision(10);
      for (const Polygon2& g : p.regions) {
        auto ring = [&](const std::vector<Vec2>& rg) {
          for (std::size_t v = 0; v < rg.size(); ++v) {
            d << (v == 0 ? 'M' : 'L') << X(f, rg[v].x + frames[f][i][0]) << ','
              << Y(rg[v].y + frames[f][i][1]) << ' ';
          }
          d << "Z ";
        };
        ring(g.outer);
        for (const auto& hole : g.holes) ring(hole);
      }
      o << "<path d=\"" << d.str() << "\" fill=\"" << color
        << "\" fill-opacity=\"0.75\" fill-rule=\"evenodd\" stroke=\"black\" "
           "stroke-width=\"1\"><title>"
        << escape(p.name) << "</title></path>\n";
    }
    // Labels at the first vertex's region centre.
    for (int i = 0; i < k; ++i) {
      Box b;
      for (const Polygon2& g : a.parts[i].regions) {
        for (const Vec2& v : g.outer) b.add(v.x + frames[f][i][0], v.y + frames[f][i][1]);
      }
      const double cx = 0.5 * (b.x0 + b.x1), cy = 0.5 * (b.y0 + b.y1);
      // Velocity arrows in the first panel.
      if (f == 0 && i < static_cast<int>(r.velocities.size())) {
        const auto& v = r.velocities[i];
        const double len = std::hypot(v[0], v[1]);
        if (len > 0.0) {
          const double s = 0.25 * size / len;
          o << "<line x1=\"" << X(0, cx) << "\" y1=\"" << Y(cy) << "\" x2=\"" << X(0, cx + s * v[0])
            << "\" y2=\"" << Y(cy + s * v[1]) << "\" stroke=\"black\" stroke-width=\"2\" "
            << "marker-end=\"url(#arrow)\"/>\n";
        }
      }
      o << "<text x=\"" << X(f, cx) << "\" y=\"" << Y(cy) << "\" font-size=\"11\" "
        << "text-anchor=\"middle\" paint-order=\"stroke\" stroke=\"white\" stroke-width=\"3\">"
        << escape(a.parts[i].name) << "</text>\n";
    }
  }
  const char* verdict = to_string(r.verdict);
  o << "<text x=\"6\" y=\"" << H - 6 << "\" font-size=\"12\">" << to_string(r.query) << ": "
    << verdict;
  if (r.hands >= 0) o << ", " << r.hands << (r.hands == 1 ? " hand" : " hands");
  o << "</text>\n</svg>\n";
  return o.str();
}

}  // namespace tsep
