// The rasterizer's stand-ins for the analytic shapes: tessellations whose vertices lie on the surface, so
// the chords fall inside it by at most the sagitta r (1 - cos(pi / n)) ~ r pi^2 / (2 n^2).
#pragma once
#include "common/scene/scene.h"
#include "common/scene/scene_builder.h"

namespace rastray::shapes {

// `segments` around the torus's big circle, and around its tube as many as give the same sagitta.
MeshData torus_mesh(const geometry::Torus& torus, int segments);
// `segments` around the axis; one band of the side, and the two cap discs when the cylinder has them.
MeshData cylinder_mesh(const geometry::Cylinder& cylinder, int segments);
// The side as a cylinder's, and a hemisphere of segments / 4 rings at each end.
MeshData capsule_mesh(const geometry::Capsule& capsule, int segments);
MeshData analytic_mesh(const AnalyticShape& shape, int segments);
// At most how many triangles analytic_mesh(shape, segments) makes, without making it (for the memory budget).
size_t analytic_mesh_triangles(const AnalyticShape& shape, int segments);

}  // namespace rastray::shapes
