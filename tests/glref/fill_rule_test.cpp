// Shared edges through pixel centres: the software rasterizer and Mesa must give every such centre to the
// same triangle (the top-left rule), compared prim id by prim id. ASCII micro-images, row 0 on top.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "glref/glref.h"
#include "renderers/renderers.h"

namespace rastray {
namespace {

constexpr int kSide = 16;

// tan(fovy/2) = 1/4 exactly, as CameraFrame computes it (tan of the double nearest pi/4 is not exactly 1,
// so 90 degrees will not do), and 4 is exact in GL's float matrix too. With the eye at the origin looking
// down -z and geometry at depth 1, world x = ndc / 4, and screen x = (4 x + 1) side / 2 is exact in the
// raster's double and in GL's float.
constexpr double kTanHalfFovy = 0.25;
double exact_fovy() {
  Camera c;
  c.fovy_deg = 2 * glm::degrees(std::atan(kTanHalfFovy));
  for (int i = 0; i < 1000 && CameraFrame(c).tan_half_fovy != kTanHalfFovy; ++i)
    c.fovy_deg = std::nextafter(c.fovy_deg, CameraFrame(c).tan_half_fovy < kTanHalfFovy ? 180.0 : 0.0);
  return c.fovy_deg;
}

// A kSide x kSide scene of triangles given by screen corners (pixels, y down), all at depth 1.
Scene screen_scene(const std::vector<std::array<glm::dvec2, 3>>& triangles) {
  Scene s;
  s.name = "fill_rule";
  s.materials.push_back(Material{});
  for (const auto& t : triangles) {
    Triangle tri;
    for (int k = 0; k < 3; ++k) {
      tri.v[k] = uint32_t(s.positions.size());
      // Screen (px, py) -> ndc (2 px / side - 1, 1 - 2 py / side) -> world (ndc tan, -1): exact for these corners.
      double ndc_x = 2 * t[k].x / kSide - 1, ndc_y = 1 - 2 * t[k].y / kSide;
      s.positions.push_back(glm::vec3(float(ndc_x * kTanHalfFovy), float(ndc_y * kTanHalfFovy), -1.0f));
    }
    s.triangles.push_back(tri);
  }
  s.camera.eye = {0, 0, 0};
  s.camera.target = {0, 0, -1};
  s.camera.up = {0, 1, 0};
  s.camera.fovy_deg = exact_fovy();
  s.camera.width = s.camera.height = kSide;
  s.camera.near_plane = 0.5;
  s.camera.far_plane = 10;
  return s;
}

// One character per pixel: the prim id as a letter, '.' where nothing is drawn.
std::string ascii(const FrameBuffer& f) {
  std::string out;
  for (int y = 0; y < f.height; ++y) {
    for (int x = 0; x < f.width; ++x) {
      uint32_t p = f.prim[f.index(x, y)];
      out += p == kNoPrim ? '.' : char('a' + p % 26);
    }
    out += '\n';
  }
  return out;
}

// Draws the triangles with both and compares pixel by pixel; returns the raster's picture.
std::string expect_same_owners(const std::vector<std::array<glm::dvec2, 3>>& triangles) {
  Scene scene = screen_scene(triangles);
  EXPECT_EQ(CameraFrame(scene.camera).tan_half_fovy, kTanHalfFovy) << "no fovy gives an exact tangent here";
  RenderOptions options;
  options.threads = 1;
  FrameBuffer raster = render_with("raster", scene, options).frame;
  FrameBuffer gl = glref::render(scene, options).frame;
  EXPECT_EQ(raster.prim, gl.prim) << "raster:\n" << ascii(raster) << "gl:\n" << ascii(gl);
  return ascii(raster);
}

using Corners = std::array<glm::dvec2, 3>;

// A square whose corners are pixel centres, cut along its main diagonal: the diagonal's centres, and those
// on the outer edges (top and left in, bottom and right out), go to exactly one triangle, in both.
TEST(GlrefFillRule, MainDiagonalThroughPixelCentres) {
  glm::dvec2 a(2.5, 2.5), b(13.5, 2.5), c(13.5, 13.5), d(2.5, 13.5);
  std::string img = expect_same_owners({Corners{a, b, c}, Corners{a, c, d}});
  EXPECT_EQ(std::count(img.begin(), img.end(), 'a') + std::count(img.begin(), img.end(), 'b'), 11 * 11) << img;
}

// The other diagonal, which slopes the other way (a right edge for one triangle, a left edge for the other).
TEST(GlrefFillRule, AntiDiagonalThroughPixelCentres) {
  glm::dvec2 a(2.5, 2.5), b(13.5, 2.5), c(13.5, 13.5), d(2.5, 13.5);
  expect_same_owners({Corners{a, b, d}, Corners{b, c, d}});
}

// A shallow diagonal (slope 1/2) through every other pixel centre, both windings.
TEST(GlrefFillRule, ShallowDiagonalBothWindings) {
  glm::dvec2 a(1.5, 3.5), b(13.5, 3.5), c(13.5, 9.5), d(1.5, 9.5);
  expect_same_owners({Corners{a, b, c}, Corners{a, c, d}});
  expect_same_owners({Corners{c, b, a}, Corners{d, c, a}});
}

// A fan of eight triangles around a pixel centre: horizontal, vertical and diagonal shared edges, and the
// shared vertex itself, all on centres; each centre has exactly one owner, the same in both.
TEST(GlrefFillRule, FanAroundPixelCentre) {
  glm::dvec2 o(8.5, 8.5);
  std::vector<glm::dvec2> ring = {{2.5, 2.5},   {8.5, 2.5},  {14.5, 2.5}, {14.5, 8.5},
                                  {14.5, 14.5}, {8.5, 14.5}, {2.5, 14.5}, {2.5, 8.5}};
  std::vector<Corners> fan;
  for (size_t i = 0; i < ring.size(); ++i) fan.push_back(Corners{o, ring[i], ring[(i + 1) % ring.size()]});
  std::string img = expect_same_owners(fan);
  EXPECT_EQ(img[8 * (kSide + 1) + 8] != '.', true) << img;  // the shared vertex is drawn
}

}  // namespace
}  // namespace rastray
