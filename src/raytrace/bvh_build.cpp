// The BVH build: binned SAH (Wald 2007) over primitive references, top-down, in place.
//
// Step 1, references: each primitive's box and id, computed once in parallel and moved by the partitions,
//   so the binning never chases an index into the scene. Boxes are 4-float vectors: growing one is two
//   instructions.
// Step 2, binning: one pass puts every centroid of a node into up to 16 bins on all three axes at once
//   (as many bins as primitives for small nodes: clearing and sweeping 16 bins costs more than it finds).
// Step 3, SAH sweep: for each axis the planes between bins, cost = area(left) n(left) + area(right) n(right)
//   with n counted in blocks of 4; the cheapest plane wins. A node of at most 4 primitives is a leaf (the
//   fast path tests 4 at a time).
// Step 4, partition around the plane (Hoare's two-sided scan, deterministic), gathering each side's box and
//   centroid box on the way: the children start with their bounds known, no extra pass.
// Step 5, parallel subtrees: a large node's two halves are built on two threads into their own node arrays,
//   then appended depth first, so the flat array is the one a single thread makes.
//
// Any finite float is fine (docs/stiff_cases.md, case 25): the bin scale and the areas are computed on
// coordinates multiplied by the power of two that brings the node to about 1 (unit_for), so bins / extent
// cannot overflow for a denormal extent, nor an area underflow at 1e-30 or overflow near FLT_MAX; a power of
// two changes no rounding, so ordinary scenes get the very tree they got before. Centroids are halves added
// (no overflow) and clamped finite. Depth is bounded: from a depth chosen from the primitive count on, every
// split is the object median, which always halves, so no tree is deeper than kBvhMaxDepth.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>
#include <utility>

#include "common/scene/analytic_shape.h"
#include "common/util/huge_pages.h"
#include "common/util/parallel.h"
#include "raytrace/bvh.h"

namespace rastray::raytrace {

namespace {

constexpr int kMaxBins = 16;
constexpr uint32_t kMaxLeaf = 4;
// From this depth on, split at the object median (which halves a node: log2(n) more levels at most). Lowered for
// more than 2^23 primitives so that the tree stays within kBvhMaxDepth (median_depth).
constexpr int kMedianDepth = 40;
constexpr uint32_t kForkMin = 16384;  // nodes smaller than this are not worth a thread

// Four floats in one register (a GCC/Clang vector: + - * and ?: work lane by lane), for boxes and centroids.
typedef float Float4 __attribute__((vector_size(16)));
typedef int32_t Int4 __attribute__((vector_size(16)));
inline Float4 min4(Float4 a, Float4 b) { return a < b ? a : b; }
inline Float4 max4(Float4 a, Float4 b) { return a > b ? a : b; }
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kFloatMax = std::numeric_limits<float>::max();

inline float largest_magnitude(Float4 lo, Float4 hi) {
  Float4 m = max4(max4(lo, -lo), max4(hi, -hi));
  return std::max({m[0], m[1], m[2]});
}

// A box as two rows of x, y, z and an unused lane: growing it is one vector min and one max.
struct Box {
  Float4 lo = {kInf, kInf, kInf, kInf};
  Float4 hi = {-kInf, -kInf, -kInf, -kInf};
  void grow(Float4 l, Float4 h) {
    lo = min4(lo, l);
    hi = max4(hi, h);
  }
  void grow(const Box& b) { grow(b.lo, b.hi); }
  // Half the surface area of the box scaled by `unit` (a power of two, unit_for): in units where the node is
  // about 1, so the products neither underflow nor overflow; the SAH compares areas only with each other.
  float half_area(float unit) const {
    Float4 d = max4(hi * unit - lo * unit, Float4{0, 0, 0, 0});
    return d[0] * d[1] + d[1] * d[2] + d[2] * d[0];
  }
};

// Step 1's reference: the box with lane 3 zero, and the primitive id. 48 bytes.
struct PrimRef {
  Box box;
  uint32_t prim;
  // The box's centre, as halves added (lo + hi overflows near FLT_MAX), clamped finite (a box reaching
  // +-inf, or an inverted one): the centre only steers the split, any finite value keeps it well defined.
  Float4 centroid() const {
    const Float4 c = 0.5f * box.lo + 0.5f * box.hi;
    const Float4 m = {kFloatMax, kFloatMax, kFloatMax, kFloatMax};
    return min4(max4(c, -m), m);  // max4 first: a NaN lane becomes -FLT_MAX
  }
};

// The float nearest below / above x: a float box that surely holds a value computed in double.
inline float float_below(double x) {
  float f = float(x);
  return double(f) > x ? std::nextafter(f, -INFINITY) : f;
}
inline float float_above(double x) {
  float f = float(x);
  return double(f) < x ? std::nextafter(f, INFINITY) : f;
}

PrimRef make_ref(const Scene& scene, uint32_t prim) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  if (prim < scene.triangles.size()) {
    for (uint32_t v : scene.triangles[prim].v) {
      lo = glm::min(lo, scene.positions[v]);
      hi = glm::max(hi, scene.positions[v]);
    }
  } else if (const Sphere* s = scene.sphere_of(prim)) {
    // In double, then rounded outward to float: far from the origin a float centre +- r would round back
    // onto the centre (at 10^7 floats are 1 apart) and the box would miss the sphere.
    const double r = double(s->radius) * (1 + 1e-5);  // a little room for the rounding of the analytic root
    for (int a = 0; a < 3; ++a) {
      lo[a] = float_below(double(s->center[a]) - r);
      hi[a] = float_above(double(s->center[a]) + r);
    }
  } else {
    // A torus, cylinder or capsule: its exact box, grown by 1e-5 of its size for the rounding of the root.
    geometry::Box3 box = shape_box(*scene.analytic_of(prim));
    glm::dvec3 pad = 1e-5 * (box.hi - box.lo);
    for (int a = 0; a < 3; ++a) {
      lo[a] = float_below(box.lo[a] - pad[a]);
      hi[a] = float_above(box.hi[a] + pad[a]);
    }
  }
  // A NaN bound (a sphere or shape with a NaN field, which no loader lets through) becomes infinite: the box
  // then holds anything, and no NaN reaches the node boxes, where min and max would drop other bounds for it.
  for (int a = 0; a < 3; ++a) {
    if (std::isnan(lo[a])) lo[a] = -INFINITY;
    if (std::isnan(hi[a])) hi[a] = INFINITY;
  }
  return PrimRef{{Float4{lo.x, lo.y, lo.z, 0}, Float4{hi.x, hi.y, hi.z, 0}}, prim};
}

// The SAH counts primitives in blocks of 4, what the fast path tests at once (Embree's block-size SAH): a
// side of 5 costs as much as one of 8, so splits come out in multiples of 4 and leaves full.
inline uint32_t blocks(uint32_t n) { return (n + kMaxLeaf - 1) / kMaxLeaf; }

// A node's range with what the parent already knows of it.
struct Range {
  uint32_t begin, end;
  Box box;  // bounds of the primitives' boxes
  Box centroids;  // bounds of their (doubled) centroids
};

class Builder {
 public:
  Builder(std::vector<PrimRef>& refs, BvhSplit split, int median_depth)
      : refs_(refs), split_(split), median_depth_(median_depth) {}

  // Builds `r` as a subtree whose root goes at out.size(); returns its depth.
  int build(const Range& r, int depth, std::vector<BvhNode>& out, int threads) {
    const uint32_t index = uint32_t(out.size());
    out.push_back(BvhNode{});
    out[index].bounds.lo = glm::vec3(r.box.lo[0], r.box.lo[1], r.box.lo[2]);
    out[index].bounds.hi = glm::vec3(r.box.hi[0], r.box.hi[1], r.box.hi[2]);
    const uint32_t count = r.end - r.begin;
    if (count <= kMaxLeaf) {
      out[index].first = r.begin;
      out[index].count = uint16_t(count);
      return depth;
    }
    Range left, right;
    int axis = split_ == BvhSplit::Sah && depth < median_depth_ ? sah_split(r, left, right) : -1;
    if (axis < 0) axis = median_split(r, left, right);
    out[index].axis = uint8_t(axis);

    // Step 5: the two halves, on two threads when both are large and a thread is free.
    int left_depth = 0, right_depth = 0;
    if (threads > 1 && count >= 2 * kForkMin) {
      std::vector<BvhNode> left_nodes, right_nodes;
      left_nodes.reserve(left.end - left.begin);
      right_nodes.reserve(right.end - right.begin);
      int left_threads = threads / 2;
      std::thread worker([&] { left_depth = build(left, depth + 1, left_nodes, left_threads); });
      right_depth = build(right, depth + 1, right_nodes, threads - left_threads);
      worker.join();
      append(out, left_nodes);
      out[index].first = uint32_t(out.size());
      append(out, right_nodes);
    } else {
      left_depth = build(left, depth + 1, out, 1);
      out[index].first = uint32_t(out.size());
      right_depth = build(right, depth + 1, out, 1);
    }
    return std::max(left_depth, right_depth);
  }

 private:
  // Steps 2-4; returns the split axis, or -1 when no plane separates anything.
  int sah_split(const Range& r, Range& left, Range& right) {
    const uint32_t count = r.end - r.begin;
    const int bins = int(std::min<uint32_t>(kMaxBins, count));
    // The centroids in units where their largest magnitude is about 1 (unit_for, per axis): there two different
    // floats are at least 2^-25 apart, so bins / extent is finite even for a denormal extent, and
    // (c - lo) * scale lies in [0, bins] (rounding can reach bins: clamped).
    Float4 unit = {1, 1, 1, 1};
    for (int a = 0; a < 3; ++a)
      unit[a] = unit_for(std::max(std::fabs(r.centroids.lo[a]), std::fabs(r.centroids.hi[a])));
    const Float4 lo = r.centroids.lo * unit, extent = r.centroids.hi * unit - lo;
    Float4 scale;
    for (int a = 0; a < 4; ++a) scale[a] = a < 3 && extent[a] > 0 ? float(bins) / extent[a] : 0.0f;
    const Int4 last = {bins - 1, bins - 1, bins - 1, bins - 1};
    auto bin_of = [&](const PrimRef& ref) {
      const Int4 b = __builtin_convertvector((ref.centroid() * unit - lo) * scale, Int4);
      return b < last ? b : last;
    };
    // Step 2: every centroid into its bin on all three axes at once.
    Box bin_box[kMaxBins][3];
    uint32_t bin_count[kMaxBins][3] = {};
    for (uint32_t i = r.begin; i < r.end; ++i) {
      const PrimRef& ref = refs_[i];
      const Int4 b = bin_of(ref);
      for (int a = 0; a < 3; ++a) {
        bin_count[b[a]][a]++;
        bin_box[b[a]][a].grow(ref.box);
      }
    }
    const float area_unit = unit_for(largest_magnitude(r.box.lo, r.box.hi));
    // Step 3: sweep the planes; right-to-left first stores the right sides' area x count.
    int best_axis = -1, best_bin = 0;
    float best_cost = std::numeric_limits<float>::infinity();
    for (int a = 0; a < 3; ++a) {
      if (!(scale[a] > 0)) continue;
      float right_cost[kMaxBins] = {};
      Box side;
      uint32_t n = 0;
      for (int b = bins - 1; b > 0; --b) {
        side.grow(bin_box[b][a]);
        n += bin_count[b][a];
        right_cost[b] = n ? side.half_area(area_unit) * float(blocks(n)) : 0.0f;
      }
      side = Box{};
      n = 0;
      for (int b = 0; b < bins - 1; ++b) {
        side.grow(bin_box[b][a]);
        n += bin_count[b][a];
        float cost =
            (n ? side.half_area(area_unit) * float(blocks(n)) : 0.0f) + right_cost[b + 1];  // constants dropped
        if (n > 0 && n < count && cost < best_cost) {
          best_cost = cost;
          best_axis = a;
          best_bin = b;
        }
      }
    }
    if (best_axis < 0) return -1;
    // Step 4: partition around the plane, with the very bin formula of step 2.
    const int a = best_axis;
    partition(r, left, right, [&](const PrimRef& ref) { return bin_of(ref)[a] <= best_bin; });
    return left.end > r.begin && left.end < r.end ? a : -1;
  }

  // The fallback: half the references on each side, on the centroids' longest axis.
  int median_split(const Range& r, Range& left, Range& right) {
    Float4 extent = r.centroids.hi - r.centroids.lo;
    int a = extent[0] >= extent[1] && extent[0] >= extent[2] ? 0 : extent[1] >= extent[2] ? 1 : 2;
    uint32_t mid = r.begin + (r.end - r.begin) / 2;
    auto key = [a](const PrimRef& x) { return x.centroid()[a]; };
    std::nth_element(
        refs_.begin() + r.begin, refs_.begin() + mid, refs_.begin() + r.end,
        [&](const PrimRef& x, const PrimRef& y) { return key(x) < key(y) || (key(x) == key(y) && x.prim < y.prim); });
    left = Range{r.begin, mid, {}, {}};
    right = Range{mid, r.end, {}, {}};
    for (Range* side : {&left, &right})
      for (uint32_t i = side->begin; i < side->end; ++i) grow(*side, refs_[i]);
    return a;
  }

  static void grow(Range& side, const PrimRef& ref) {
    Float4 c = ref.centroid();
    side.box.grow(ref.box);
    side.centroids.grow(c, c);
  }

  // Hoare's partition: scan from both ends, swap the misplaced pairs; each side's bounds grow as it goes.
  template <class GoesLeft>
  void partition(const Range& r, Range& left, Range& right, GoesLeft goes_left) {
    left = Range{r.begin, r.begin, {}, {}};
    right = Range{r.end, r.end, {}, {}};
    uint32_t i = r.begin, j = r.end;
    while (true) {
      while (i < j && goes_left(refs_[i])) grow(left, refs_[i++]);
      while (i < j && !goes_left(refs_[j - 1])) grow(right, refs_[--j]);
      if (i >= j) break;
      std::swap(refs_[i], refs_[j - 1]);
      grow(left, refs_[i++]);
      grow(right, refs_[--j]);
    }
    left.end = right.begin = i;
  }

  // Appends a subtree built at index 0 of its own array: inner nodes' second-child indices move with it.
  static void append(std::vector<BvhNode>& out, const std::vector<BvhNode>& sub) {
    const uint32_t offset = uint32_t(out.size());
    for (BvhNode n : sub) {
      if (n.count == 0) n.first += offset;
      out.push_back(n);
    }
  }

  std::vector<PrimRef>& refs_;
  BvhSplit split_;
  int median_depth_;
};

// The depth from which every split is the object median: kMedianDepth, or less for more than 2^24 primitives,
// so that the halvings below it (ceil(log2 n) - 2 levels at most) end within kBvhMaxDepth.
int median_depth(uint32_t n) {
  int log2_n = 0;
  while (log2_n < 32 && (uint64_t(1) << log2_n) < n) ++log2_n;
  return std::min(kMedianDepth, kBvhMaxDepth - log2_n);
}

}  // namespace

Bounds primitive_bounds(const Scene& scene, uint32_t prim) {
  PrimRef r = make_ref(scene, prim);
  Bounds b;
  b.lo = glm::vec3(r.box.lo[0], r.box.lo[1], r.box.lo[2]);
  b.hi = glm::vec3(r.box.hi[0], r.box.hi[1], r.box.hi[2]);
  return b;
}

int build_bvh(const Scene& scene, int threads, std::vector<BvhNode>& nodes, std::vector<uint32_t>& prims,
              BvhSplit split) {
  const uint32_t n = uint32_t(scene.primitive_count());
  threads = resolve_threads(threads);
  nodes.clear();
  prims.clear();
  if (n == 0) {
    nodes.push_back(BvhNode{});  // an empty box: every ray misses it
    return 1;
  }
  // Step 1: the references and the root's bounds, in parallel.
  std::vector<PrimRef> refs;
  reserve_on_huge_pages(refs, n);
  refs.resize(n);
  std::vector<Range> partial(size_t(threads), Range{0, 0, {}, {}});
  parallel_for(n, 65536, threads, [&](size_t b, size_t e, int worker) {
    for (size_t i = b; i < e; ++i) {
      refs[i] = make_ref(scene, uint32_t(i));
      Float4 c = refs[i].centroid();
      partial[size_t(worker)].box.grow(refs[i].box);
      partial[size_t(worker)].centroids.grow(c, c);
    }
  });
  Range root{0, n, {}, {}};
  for (const Range& p : partial) {
    root.box.grow(p.box);
    root.centroids.grow(p.centroids);
  }
  reserve_on_huge_pages(nodes, n);  // about 0.8 n nodes with leaves of up to 4: one allocation, no copy
  int depth = Builder(refs, split, median_depth(n)).build(root, 1, nodes, threads);
  prims.resize(n);
  for (uint32_t i = 0; i < n; ++i) prims[i] = refs[i].prim;
  return depth;
}

}  // namespace rastray::raytrace
