#include <catch2/catch.hpp>

#include <fstream>
#include <iterator>

#include "specquad/render/camera.hpp"
#include "specquad/render/colorbar.hpp"
#include "specquad/render/font.hpp"
#include "specquad/render/labels.hpp"
#include "specquad/render/png_io.hpp"
#include "specquad/render/scene.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;
using namespace specquad::render;
using Eigen::Vector3d;

namespace {

constexpr Rgb kRed = rgb8(220, 30, 30), kBlue = rgb8(30, 30, 220), kBlack = rgb8(0, 0, 0);

/// An axis-aligned square [x0, x0 + side]^2 at height z, as two flat triangles.
void add_square(Scene& s, double x0, double y0, double side, double z, const Rgb& c) {
  const Vector3d a(x0, y0, z), b(x0 + side, y0, z), d(x0 + side, y0 + side, z), e(x0, y0 + side, z);
  s.add_flat_triangle(a, b, d, c);
  s.add_flat_triangle(a, d, e, c);
}

/// A red square facing the (top) camera, a blue one behind it, partly hidden.
Scene two_squares(bool blue_first) {
  Scene s;
  if (blue_first) add_square(s, 0, 0, 1, -1, kBlue);
  add_square(s, -0.5, -0.5, 1, 0, kRed);
  if (!blue_first) add_square(s, 0, 0, 1, -1, kBlue);
  return s;
}

RenderOptions top_view(int w = 200, int h = 160) {
  RenderOptions o;
  o.width = w, o.height = h, o.view = View{0, 90}, o.supersample = 2;
  return o;
}

/// The picture pixel showing scene point (x, y, 0) under the camera the options give.
std::pair<int, int> pixel_of(const Scene& s, const RenderOptions& o, double x, double y) {
  const Camera cam(*o.view, s.all_points(), {0, 0, double(o.width), double(o.height)}, o.margin);
  const Vector3d p = cam.project({x, y, 0});
  return {static_cast<int>(p.x()), static_cast<int>(p.y())};
}

bool close(const Rgb& a, const Rgb& b, float tol = 2.5f / 255) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

float luminance(const Rgb& c) {
  return 0.3f * c.r + 0.59f * c.g + 0.11f * c.b;
}

}  // namespace

TEST_CASE("background where nothing is, the face colour where a face is", "[render]") {
  const Scene s = two_squares(false);
  const RenderOptions o = top_view();
  const Image img = render_scene(s, o);
  REQUIRE(img.width == 200);
  REQUIRE(img.height == 160);
  for (auto [x, y] : {std::pair{0, 0}, {199, 0}, {0, 159}, {199, 159}})
    CHECK(img.at(x, y) == rgb8(255, 255, 255));
  const Camera cam(*o.view, s.all_points(), {0, 0, 200, 160}, o.margin);
  const Rgb lit = scaled(kRed, lambert(Vector3d::UnitZ(), cam));
  const auto [cx, cy] = pixel_of(s, o, -0.2, -0.2);
  CHECK(close(img.at(cx, cy), lit));
}

TEST_CASE("triangles sharing an edge leave no crack", "[render]") {
  // A grid of quads, each split along a diagonal that runs through pixel centres at many picture
  // sizes: rounding must not make both triangles reject a pixel on their shared edge.
  int holes = 0;
  for (int n = 60; n < 140; ++n)
    for (int diagonal = 0; diagonal < 2; ++diagonal) {
      Scene s;
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
          const Vector3d p[4] = {{i + 0.0, j + 0.0, 0},
                                 {i + 1.0, j + 0.0, 0},
                                 {i + 1.0, j + 1.0, 0},
                                 {i + 0.0, j + 1.0, 0}};
          const int k = diagonal;
          s.add_flat_triangle(p[k], p[k + 1], p[k + 2], kRed);
          s.add_flat_triangle(p[k], p[k + 2], p[(k + 3) % 4], kRed);
        }
      RenderOptions o = top_view(n, n);
      o.supersample = 1, o.margin = 0;
      const Image img = render_scene(s, o);
      for (int y = 1; y + 1 < n; ++y)
        for (int x = 1; x + 1 < n; ++x) holes += img.at(x, y) == rgb8(255, 255, 255);
    }
  CHECK(holes == 0);
}

TEST_CASE("the z-buffer hides the square behind, whatever the drawing order", "[render]") {
  for (bool blue_first : {false, true}) {
    const Scene s = two_squares(blue_first);
    const RenderOptions o = top_view();
    const Image img = render_scene(s, o);
    const auto [hx, hy] = pixel_of(s, o, 0.25, 0.25);  // blue behind red: red wins
    CHECK(img.at(hx, hy).r > 0.8f);
    CHECK(img.at(hx, hy).b < 0.2f);
    const auto [vx, vy] = pixel_of(s, o, 0.75, 0.75);  // blue alone
    CHECK(img.at(vx, vy).b > 0.8f);
    CHECK(img.at(vx, vy).r < 0.2f);
  }
}

TEST_CASE("a line on the surface is drawn, a line behind it is hidden", "[render]") {
  Scene s = two_squares(false);
  s.lines.push_back({{Vector3d(-0.4, -0.3, 0), Vector3d(0.4, -0.3, 0)}, kBlack, 2});
  s.lines.push_back({{Vector3d(0.1, 0.2, -1), Vector3d(0.4, 0.2, -1)}, kBlack, 2});
  const RenderOptions o = top_view();
  const Image img = render_scene(s, o);
  const auto [ex, ey] = pixel_of(s, o, 0.0, -0.3);
  CHECK(luminance(img.at(ex, ey)) < 0.15f);
  const auto [hx, hy] = pixel_of(s, o, 0.25, 0.2);
  CHECK(img.at(hx, hy).r > 0.8f);
}

TEST_CASE("a line on a surface seen at a grazing angle stays visible", "[render]") {
  Scene s;
  // The plane y = 0 tilted by 80 degrees away from a front view.
  const double c = std::cos(80 * M_PI / 180), sn = std::sin(80 * M_PI / 180);
  auto at = [&](double u, double v) { return Vector3d(u, v * c, v * sn); };
  for (int i = 0; i < 20; ++i) {
    const double v0 = -1 + 0.1 * i, v1 = v0 + 0.1;
    s.add_flat_triangle(at(-1, v0), at(1, v0), at(1, v1), kRed);
    s.add_flat_triangle(at(-1, v0), at(1, v1), at(-1, v1), kRed);
  }
  Polyline line{{}, kBlack, 1.5};
  for (int i = 0; i <= 40; ++i) line.points.push_back(at(0.3 * std::sin(i * 0.3), -1 + 0.05 * i));
  s.lines.push_back(line);
  RenderOptions o;
  o.width = 200, o.height = 200, o.view = View{0, 0}, o.supersample = 2;
  const Image img = render_scene(s, o);
  int dark = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) dark += luminance(img.at(x, y)) < 0.2f;
  CHECK(dark > 60);
}

TEST_CASE("markers and labels put their pixels where they belong", "[render]") {
  Scene s = two_squares(false);
  s.markers.push_back({Vector3d(-0.3, 0.3, 0), rgb8(0, 200, 0), 10});
  const RenderOptions o = top_view();
  Image img = render_scene(s, o);
  const auto [mx, my] = pixel_of(s, o, -0.3, 0.3);
  CHECK(img.at(mx, my).g > 0.7f);
  CHECK(img.at(mx, my).r < 0.2f);
  draw_labels(img, {"specquad"}, 1);
  int dark = 0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 60; ++x) dark += luminance(img.at(x, y)) < 0.3f;
  CHECK(dark > 40);
  CHECK(text_width("abc", 2) == 34);
  const auto wrapped = wrap_labels({"one two three"}, text_width("one two", 1), 1);
  REQUIRE(wrapped.size() == 2);
  CHECK(wrapped[0] == "one two");
  CHECK(wrapped[1] == "  three");
  CHECK(glyph_pixel('|', 2, 3));
  CHECK(!glyph_pixel(' ', 2, 3));
}

TEST_CASE("colour bar shows its map's ends", "[render]") {
  Image img(120, 200, rgb8(255, 255, 255));
  const ColorBar bar{sequential_map, "r", "1", "2", "3"};
  draw_colorbar(img, 10, 10, 180, bar, 1);
  CHECK(close(img.at(14, 10 + line_height(1) + 5), sequential_map(1), 0.03f));
  CHECK(close(img.at(14, 184), sequential_map(0), 0.03f));
  CHECK(colorbar_width(bar, 1) > 8);
}

TEST_CASE("colour maps: diverging is neutral at 0 and symmetric in lightness", "[render]") {
  const Rgb mid = diverging_map(0);
  CHECK(std::abs(mid.r - mid.g) < 0.05f);
  CHECK(diverging_map(-1).b > diverging_map(-1).r);
  CHECK(diverging_map(1).r > diverging_map(1).b);
  CHECK(luminance(sequential_map(0)) < luminance(sequential_map(0.5)));
  CHECK(luminance(sequential_map(0.5)) < luminance(sequential_map(1)));
  CHECK(pastel(0) != pastel(1));
}

TEST_CASE("views: presets, azimuth,elevation, rejects, automatic choice", "[render]") {
  CHECK(parse_view("top")->elevation_deg == 90);
  CHECK(parse_view("30,-20")->azimuth_deg == 30);
  CHECK(!parse_view("sideways"));
  CHECK(!parse_view("0,100"));
  CHECK(!parse_view("10,"));
  CHECK(auto_view({2, 2, 0}).elevation_deg == 90);
  CHECK(auto_view({2, 2, 1}).elevation_deg == 30);
  const Camera top(View{0, 90}, {Vector3d(-1, -1, 0), Vector3d(1, 1, 0)}, {0, 0, 100, 100}, 0);
  CHECK(top.project({1, 1, 0}).isApprox(Vector3d(100, 0, 0)));
  CHECK(top.project({0, 0, 1}).z() < top.project({0, 0, 0}).z());
}

TEST_CASE("a y-up model: the up frame, its automatic view and screen up", "[render]") {
  CHECK(from_up_frame('y', Vector3d::UnitZ()).isApprox(Vector3d::UnitY()));
  CHECK(from_up_frame('x', Vector3d::UnitZ()).isApprox(Vector3d::UnitX()));
  CHECK(from_up_frame('z', Vector3d(1, 2, 3)).isApprox(Vector3d(1, 2, 3)));
  // A domain flat in y is planar seen from "above" when y is up.
  CHECK(auto_view({2, 0, 2}, 'y').elevation_deg == 90);
  CHECK(auto_view({2, 0, 2}, 'y').up == 'y');
  // The three-quarter view of a y-up box: world +y points up on the screen.
  const Camera cam(View{35, 30, 'y'}, {Vector3d(-1, -1, -1), Vector3d(1, 1, 1)}, {0, 0, 100, 100},
                   0);
  CHECK(cam.up().dot(Vector3d::UnitY()) > 0.8);
  CHECK(cam.project({0, 1, 0}).y() < cam.project({0, -1, 0}).y());  // higher y, higher on screen
  // Looking straight down the up axis still gives a valid frame.
  const Camera top(View{0, 90, 'y'}, {Vector3d(-1, 0, -1), Vector3d(1, 0, 1)}, {0, 0, 100, 100}, 0);
  CHECK(top.towards_camera().isApprox(Vector3d::UnitY()));
  CHECK(std::abs(top.up().dot(top.towards_camera())) < 1e-12);
}

TEST_CASE("PNG round trip keeps every byte, the same picture gives the same file", "[render]") {
  testing::ScratchDir dir("render");
  const Image img = render_scene(two_squares(false), top_view(64, 48));
  write_png(dir.path() / "a.png", img);
  write_png(dir.path() / "b.png", img);
  const Image back = read_png(dir.path() / "a.png");
  CHECK(back.width == 64);
  CHECK(back.height == 48);
  CHECK(back.rgb == img.rgb);
  auto bytes = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(bytes(dir.path() / "a.png") == bytes(dir.path() / "b.png"));
  CHECK_THROWS(read_png(dir.path() / "missing.png"));
}
