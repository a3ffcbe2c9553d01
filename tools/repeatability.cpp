// repeatability: how often a detector finds the same scene points in two views related by
// a known homography (Schmid et al.; the measure of Rosten and Drummond's papers).
//
//   repeatability --data DIR [--threshold 5] [--svg FILE] [--markdown FILE]
//
// Views: graf1 -> graf3 of the Oxford set with its ground truth H1to3p.xml, and each
// bundled photograph against itself warped by generated homographies (rotation, scale,
// perspective), blurred, noisy or relit; a quarter turn is the control (grid and circles
// are invariant under it: FAST must come out at 100 %). A keypoint is useful when it and its
// projection into the other view both lie at least kMargin pixels inside their views (where
// a circle and its NMS neighbours fit, and so away from the edge-replicated band of a
// warped view), to within kEdgeTolerance of the margin's line. For
// each detector the useful keypoints of each view are ranked by score and the top k kept
// (with the keypoints tied with the k-th: the same as detecting at threshold = k-th score;
// --exact-k takes exactly k); a kept keypoint is repeated when a kept keypoint of the other
// view lies within 1.5 pixels of its projection. Both directions are pooled:
// R = (repeated A->B + repeated B->A) / (kept A + kept B), and scenes of one kind likewise.
//
// Ranking by the threshold score is the same as detecting at a varying threshold (a corner
// with score s survives NMS at t = s exactly when it survives at any lower t), so those
// curves are the paper's "repeatability against number of corners".
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "fastcorner/fastcorner.hpp"
#include "gray_image.hpp"
#include "image_warp.hpp"

#ifdef FASTCORNER_TOOLS_HAVE_OPENCV
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace {

using fctools::Gray;

constexpr double kRadius = 1.5;
constexpr double kMargin = 4.0;
const int kKeep[] = {50, 100, 200, 300, 500, 750, 1000, 1500, 2000};
constexpr int kKeepCount = sizeof(kKeep) / sizeof(kKeep[0]);

struct Point {
  double x, y, score;
};

// Keypoints ranked by score, highest first; ties keep raster order (stable sort).
using DetectFn = std::function<std::vector<Point>(const Gray&)>;
struct DetectorSpec {
  std::string name;
  DetectFn detect;
};

std::vector<Point> ranked(std::vector<Point> pts) {
  std::stable_sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.score > b.score; });
  return pts;
}

DetectFn fastcorner_detector(fastcorner::Pattern pattern, fastcorner::Score score, int threshold) {
  return [=](const Gray& g) {
    fastcorner::Options o;
    o.pattern = pattern;
    o.score = score;
    o.threshold = threshold;
    fastcorner::Detector det;
    std::vector<fastcorner::Keypoint> kps;
    det.detect({g.pixels.data(), g.width, g.height, g.width}, o, kps);
    std::vector<Point> pts;
    for (const fastcorner::Keypoint& k : kps) pts.push_back({double(k.x), double(k.y), double(k.score)});
    return ranked(pts);
  };
}

#ifdef FASTCORNER_TOOLS_HAVE_OPENCV
cv::Mat as_mat(const Gray& g) {
  return cv::Mat(g.height, g.width, CV_8UC1, const_cast<std::uint8_t*>(g.pixels.data()));
}

DetectFn opencv_fast(int threshold) {
  return [=](const Gray& g) {
    std::vector<cv::KeyPoint> kps;
    cv::FAST(as_mat(g), kps, threshold, true, cv::FastFeatureDetector::TYPE_9_16);
    std::vector<Point> pts;
    for (const cv::KeyPoint& k : kps) pts.push_back({k.pt.x, k.pt.y, k.response});
    return ranked(pts);
  };
}

// Harris response (block 3, Sobel 3, k = 0.04), 3x3 non-maximum suppression (strictly
// greater than the 8 neighbours), positive responses only.
DetectFn opencv_harris() {
  return [](const Gray& g) {
    cv::Mat r;
    cv::cornerHarris(as_mat(g), r, 3, 3, 0.04);
    std::vector<Point> pts;
    for (int y = 1; y + 1 < r.rows; ++y)
      for (int x = 1; x + 1 < r.cols; ++x) {
        const float v = r.at<float>(y, x);
        if (v <= 0) continue;
        bool peak = true;
        for (int dy = -1; dy <= 1 && peak; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if ((dx || dy) && r.at<float>(y + dy, x + dx) >= v) { peak = false; break; }
        if (peak) pts.push_back({double(x), double(y), double(v)});
      }
    return ranked(pts);
  };
}
#endif

Eigen::Vector2d project(const Eigen::Matrix3d& H, double x, double y) {
  const Eigen::Vector3d q = H * Eigen::Vector3d(x, y, 1.0);
  return {q.x() / q.z(), q.y() / q.z()};
}

// Buckets of 2x2-pixel... cells of side kRadius*2 for the "any keypoint within 1.5 px" query.
class PointGrid {
 public:
  PointGrid(const std::vector<Point>& pts, std::size_t count, int width, int height)
      : cols_(width / kCell + 1), rows_(height / kCell + 1), cells_(cols_ * rows_) {
    for (std::size_t i = 0; i < count; ++i) {
      const int cx = int(pts[i].x) / kCell, cy = int(pts[i].y) / kCell;
      cells_[cy * cols_ + cx].push_back({pts[i].x, pts[i].y});
    }
  }
  bool any_within(const Eigen::Vector2d& p, double radius) const {
    const int cx = int(std::floor(p.x() / kCell)), cy = int(std::floor(p.y() / kCell));
    for (int y = cy - 1; y <= cy + 1; ++y)
      for (int x = cx - 1; x <= cx + 1; ++x) {
        if (x < 0 || y < 0 || x >= cols_ || y >= rows_) continue;
        for (const Eigen::Vector2d& q : cells_[y * cols_ + x])
          if ((q - p).squaredNorm() <= radius * radius) return true;
      }
    return false;
  }

 private:
  static constexpr int kCell = 4;  // >= 2 * kRadius: the 3x3 cells around p cover the disc
  int cols_, rows_;
  std::vector<std::vector<Eigen::Vector2d>> cells_;
};

struct Tally {
  double repeated[kKeepCount] = {};
  double useful[kKeepCount] = {};
  double kept[kKeepCount] = {};  // keypoints actually kept (fewer than k when few were found)
  double views[kKeepCount] = {};
  void add(const Tally& o) {
    for (int i = 0; i < kKeepCount; ++i) {
      repeated[i] += o.repeated[i];
      useful[i] += o.useful[i];
      kept[i] += o.kept[i];
      views[i] += o.views[i];
    }
  }
  double rate(int i) const { return useful[i] > 0 ? repeated[i] / useful[i] : 0.0; }
};

// An integer pixel projected by a quarter turn lands 1e-13 or so off an integer: without a
// tolerance a keypoint on the margin's line counted in one direction and not the other.
constexpr double kEdgeTolerance = 1e-6;
bool inside(const Eigen::Vector2d& p, const Gray& img) {
  const double lo = kMargin - kEdgeTolerance;
  return p.x() >= lo && p.y() >= lo && p.x() <= img.width - 1 - lo && p.y() <= img.height - 1 - lo;
}

// One direction: keypoints of `from` projected by H into `to`'s frame.
void tally_direction(const std::vector<Point>& from, std::size_t nf, const std::vector<Point>& to,
                     std::size_t nt, const Eigen::Matrix3d& H, const Gray& to_img, double& rep,
                     double& useful) {
  const PointGrid grid(to, nt, to_img.width, to_img.height);
  for (std::size_t i = 0; i < nf; ++i) {
    const Eigen::Vector2d p = project(H, from[i].x, from[i].y);
    if (!inside(p, to_img)) continue;
    useful += 1;
    if (grid.any_within(p, kRadius)) rep += 1;
  }
}

// Ties at the cut: with g_include_ties, every keypoint scoring as much as the k-th one is
// kept too (detection at threshold = the k-th score, the papers' way of varying the count);
// otherwise exactly k, the tied ones taken in raster order.
bool g_include_ties = true;
std::size_t kept_count(const std::vector<Point>& pts, int k) {
  std::size_t n = std::min<std::size_t>(k, pts.size());
  if (g_include_ties)
    while (n > 0 && n < pts.size() && pts[n].score == pts[n - 1].score) ++n;
  return n;
}

// The keypoints of `pts` (ranked) that lie inside their own view `own` and whose projection
// by H falls inside `other`, still ranked. (A keypoint within the margin of its own border
// has NMS neighbours there that were never tested, while the other view tests them and may
// suppress it: the margin applies in both views.)
std::vector<Point> in_common_part(const std::vector<Point>& pts, const Gray& own,
                                  const Eigen::Matrix3d& H, const Gray& other) {
  std::vector<Point> out;
  for (const Point& p : pts)
    if (inside(Eigen::Vector2d(p.x, p.y), own) && inside(project(H, p.x, p.y), other)) out.push_back(p);
  return out;
}

// The top k are taken among the keypoints of the part both views show, so that a view
// showing less of the scene does not spend its k on points the other cannot have.
Tally evaluate(const DetectorSpec& d, const Gray& a, const Gray& b, const Eigen::Matrix3d& H) {
  const Eigen::Matrix3d Hinv = H.inverse();
  const std::vector<Point> pa = in_common_part(d.detect(a), a, H, b);
  const std::vector<Point> pb = in_common_part(d.detect(b), b, Hinv, a);
  Tally t;
  for (int i = 0; i < kKeepCount; ++i) {
    const std::size_t na = kept_count(pa, kKeep[i]), nb = kept_count(pb, kKeep[i]);
    tally_direction(pa, na, pb, nb, H, b, t.repeated[i], t.useful[i]);
    tally_direction(pb, nb, pa, na, Hinv, a, t.repeated[i], t.useful[i]);
    t.kept[i] = double(na + nb);
    t.views[i] = 2;
  }
  return t;
}

struct Scene {
  std::string kind;  // the column of the table
  Gray a, b;
  Eigen::Matrix3d H;  // a -> b
};

bool load(const std::string& path, Gray& g) {
  std::string error;
  if (fctools::load_gray(path, g, error)) return true;
  std::fprintf(stderr, "repeatability: %s: %s\n", path.c_str(), error.c_str());
  return false;
}

// The SVG plot: repeatability against keypoints kept, one panel per scene group.
std::string svg_plot(const std::vector<DetectorSpec>& dets, const std::vector<std::string>& panels,
                     const std::vector<std::vector<Tally>>& tallies /* [panel][detector] */) {
  const int pw = 420, ph = 300, left = 55, top = 40, gap = 30;
  const int width = left + int(panels.size()) * (pw + gap) + 170, height = top + ph + 60;
  const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
                           "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#000000", "#aaaa00"};
  std::string s;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                width, height);
  s += buf;
  const double kmax = std::log(kKeep[kKeepCount - 1]), kmin = std::log(kKeep[0]);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const int x0 = left + int(p) * (pw + gap), y0 = top;
    std::snprintf(buf, sizeof buf,
                  "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\" font-size=\"14\">%s</text>\n"
                  "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"none\" stroke=\"black\"/>\n",
                  x0 + pw / 2, y0 - 12, panels[p].c_str(), x0, y0, pw, ph);
    s += buf;
    for (int r = 0; r <= 10; r += 2) {  // y: repeatability 0 .. 100 %
      const double y = y0 + ph - ph * r / 10.0;
      std::snprintf(buf, sizeof buf,
                    "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" stroke=\"#ddd\"/>"
                    "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">%d%%</text>\n",
                    x0, y, x0 + pw, y, x0 - 4, y + 4, r * 10);
      s += buf;
    }
    for (int i = 0; i < kKeepCount; ++i) {  // x: keypoints kept per view, log scale
      const double x = x0 + pw * (std::log(kKeep[i]) - kmin) / (kmax - kmin);
      std::snprintf(buf, sizeof buf,
                    "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" stroke=\"#eee\"/>"
                    "<text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">%d</text>\n",
                    x, y0, x, y0 + ph, x, y0 + ph + 16, kKeep[i]);
      s += buf;
    }
    std::snprintf(buf, sizeof buf, "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">keypoints kept per view (top k by score)</text>\n",
                  x0 + pw / 2, y0 + ph + 36);
    s += buf;
    for (std::size_t d = 0; d < dets.size(); ++d) {
      std::string pts;
      for (int i = 0; i < kKeepCount; ++i) {
        const double x = x0 + pw * (std::log(kKeep[i]) - kmin) / (kmax - kmin);
        const double y = y0 + ph - ph * tallies[p][d].rate(i);
        std::snprintf(buf, sizeof buf, "%.1f,%.1f ", x, y);
        pts += buf;
      }
      const bool dashed = dets[d].name.find("sad") != std::string::npos;
      std::snprintf(buf, sizeof buf, "<polyline points=\"%s\" fill=\"none\" stroke=\"%s\" stroke-width=\"1.6\"%s/>\n",
                    pts.c_str(), colours[d % 12], dashed ? " stroke-dasharray=\"5,3\"" : "");
      s += buf;
    }
  }
  const int lx = left + int(panels.size()) * (pw + gap);
  for (std::size_t d = 0; d < dets.size(); ++d) {
    const int ly = top + 10 + int(d) * 18;
    const bool dashed = dets[d].name.find("sad") != std::string::npos;
    std::snprintf(buf, sizeof buf,
                  "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"%s\" stroke-width=\"2\"%s/>"
                  "<text x=\"%d\" y=\"%d\">%s</text>\n",
                  lx, ly, lx + 24, ly, colours[d % 12], dashed ? " stroke-dasharray=\"5,3\"" : "",
                  lx + 30, ly + 4, dets[d].name.c_str());
    s += buf;
  }
  s += "</svg>\n";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = "data", svg_path, md_path;
  int threshold = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--data" && i + 1 < argc) data = argv[++i];
    else if (a == "--threshold" && i + 1 < argc) threshold = std::atoi(argv[++i]);
    else if (a == "--svg" && i + 1 < argc) svg_path = argv[++i];
    else if (a == "--markdown" && i + 1 < argc) md_path = argv[++i];
    else if (a == "--exact-k") g_include_ties = false;
    else {
      std::fprintf(stderr, "usage: repeatability [--data DIR] [--threshold T] [--svg FILE] [--markdown FILE] [--exact-k]\n");
      return 2;
    }
  }

  // Detectors.
  std::vector<DetectorSpec> dets;
  const char* pnames[] = {"9_16", "10_16", "11_16", "12_16"};
  for (int score = 0; score < 2; ++score)
    for (int p = 0; p < 4; ++p)
      dets.push_back({std::string("FAST ") + pnames[p] + (score ? " sad" : " threshold"),
                      fastcorner_detector(static_cast<fastcorner::Pattern>(p),
                                          score ? fastcorner::Score::sad : fastcorner::Score::threshold,
                                          threshold)});
#ifdef FASTCORNER_TOOLS_HAVE_OPENCV
  dets.push_back({"OpenCV FAST 9_16", opencv_fast(threshold)});
  dets.push_back({"OpenCV Harris", opencv_harris()});
#endif

  // Scenes.
  std::vector<Scene> scenes;
  Gray g1, g3;
  Eigen::Matrix3d h13;
  std::string error;
  if (!load(data + "/graf1.png", g1) || !load(data + "/graf3.png", g3)) return 1;
  if (!fctools::read_opencv_matrix3(data + "/H1to3p.xml", h13, error)) {
    std::fprintf(stderr, "repeatability: %s/H1to3p.xml: %s\n", data.c_str(), error.c_str());
    return 1;
  }
  scenes.push_back({"graf 1->3", g1, g3, h13});
  const char* photos[] = {"astronaut.png", "box_in_scene.png", "camera.png", "coffee.png", "graf1.png"};
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  unsigned seed = 1;
  for (const char* name : photos) {
    Gray a;
    if (!load(data + "/" + name, a)) return 1;
    const double cx = (a.width - 1) / 2.0, cy = (a.height - 1) / 2.0;
    const struct { const char* kind; Eigen::Matrix3d H; } warps[] = {
        {"rot 15", fctools::rotation_about(cx, cy, 15)},
        {"rot 45", fctools::rotation_about(cx, cy, 45)},
        {"scale 0.75", fctools::scaling_about(cx, cy, 0.75)},
        {"scale 1.33", fctools::scaling_about(cx, cy, 1.0 / 0.75)},
        {"persp", fctools::perspective_about(cx, cy, 0.6)},
        // A control: the pixel grid and the circles are invariant under a quarter turn, so
        // a correct evaluation must give FAST (nearly) 100 %.
        {"rot 90", fctools::rotation_about(cx, cy, 90)},
    };
    for (const auto& w : warps) scenes.push_back({w.kind, a, fctools::warp_bilinear(a, w.H), w.H});
    scenes.push_back({"blur 1", a, fctools::gaussian_blur(a, 1.0), I});
    scenes.push_back({"blur 2", a, fctools::gaussian_blur(a, 2.0), I});
    scenes.push_back({"noise 5", a, fctools::add_noise(a, 5.0, seed++), I});
    scenes.push_back({"noise 10", a, fctools::add_noise(a, 10.0, seed++), I});
    scenes.push_back({"light", a, fctools::relight(a, 0.5, 40.0), I});
  }
  std::vector<std::string> kinds;
  for (const Scene& s : scenes)
    if (std::find(kinds.begin(), kinds.end(), s.kind) == kinds.end()) kinds.push_back(s.kind);

  // tallies[kind][detector]; and all synthetic geometric warps pooled.
  std::vector<std::vector<Tally>> by_kind(kinds.size(), std::vector<Tally>(dets.size()));
  std::vector<Tally> geometric(dets.size()), photometric(dets.size());
  for (const Scene& s : scenes) {
    const std::size_t kind = std::find(kinds.begin(), kinds.end(), s.kind) - kinds.begin();
    for (std::size_t d = 0; d < dets.size(); ++d) {
      const Tally t = evaluate(dets[d], s.a, s.b, s.H);
      by_kind[kind][d].add(t);
      if (s.kind == "rot 90") continue;  // the control is not pooled
      if (s.kind.rfind("rot", 0) == 0 || s.kind.rfind("scale", 0) == 0 || s.kind == "persp")
        geometric[d].add(t);
      else if (s.kind != "graf 1->3")
        photometric[d].add(t);
    }
  }

  std::string md;
  char buf[256];
  const int headline = 4;  // k = 500
  std::snprintf(buf, sizeof buf, "### Repeatability (%%) with the top %d keypoints per view, by kind of view change\n\n",
                kKeep[headline]);
  md += buf;
  md += "| detector |";
  for (const std::string& k : kinds) md += " " + k + " |";
  md += "\n|---|";
  for (std::size_t i = 0; i < kinds.size(); ++i) md += "---:|";
  md += "\n";
  for (std::size_t d = 0; d < dets.size(); ++d) {
    md += "| " + dets[d].name + " |";
    for (std::size_t k = 0; k < kinds.size(); ++k) {
      std::snprintf(buf, sizeof buf, " %.1f |", 100 * by_kind[k][d].rate(headline));
      md += buf;
    }
    md += "\n";
  }
  const struct { const char* title; const std::vector<Tally>* t; } curves[] = {
      {"graf1 -> graf3 (real viewpoint change, about 40 degrees)", &by_kind[0]},
      {"synthetic geometric warps pooled (rotations, scalings, perspective; 5 photographs)", &geometric},
      {"photometric changes pooled (blur, noise, lighting; 5 photographs)", &photometric},
  };
  for (const auto& c : curves) {
    md += std::string("\n### Repeatability (%) against keypoints kept per view: ") + c.title + "\n\n| detector |";
    for (int i = 0; i < kKeepCount; ++i) {
      std::snprintf(buf, sizeof buf, " %d |", kKeep[i]);
      md += buf;
    }
    md += "\n|---|";
    for (int i = 0; i < kKeepCount; ++i) md += "---:|";
    md += "\n";
    for (std::size_t d = 0; d < dets.size(); ++d) {
      md += "| " + dets[d].name + " |";
      for (int i = 0; i < kKeepCount; ++i) {
        const Tally& t = (*c.t)[d];
        // Mark points where the detector found fewer than k on average (curve saturates).
        const bool short_of_k = t.views[i] > 0 && t.kept[i] / t.views[i] < kKeep[i] - 0.5;
        std::snprintf(buf, sizeof buf, " %.1f%s |", 100 * t.rate(i), short_of_k ? "*" : "");
        md += buf;
      }
      md += "\n";
    }
  }
  std::snprintf(buf, sizeof buf,
                "\n`*`: the detector found fewer than k keypoints per view on average (at t = %d).\n"
                "%zu view pairs; match radius %.1f px; useful = the keypoint and its projection at least %.0f px inside their views.\n",
                threshold, scenes.size(), kRadius, kMargin);
  md += buf;
  std::fputs(md.c_str(), stdout);
  if (!md_path.empty()) std::ofstream(md_path) << md;
  if (!svg_path.empty()) {
    std::vector<std::vector<Tally>> panels = {by_kind[0], geometric, photometric};
    std::ofstream(svg_path) << svg_plot(dets, {"graf1 -> graf3 (real, ~40 deg viewpoint)",
                                               "synthetic warps (rotation, scale, perspective)",
                                               "blur, noise, lighting"},
                                        panels);
  }
  return 0;
}
