// The scene file's tori, cylinders and capsules, one entry each: its fields read and checked (a bad one is
// an InputError naming the field), the shape returned. The material is the caller's (it knows the names).
#pragma once
#include "common/scene/load/json_fields.h"
#include "common/scene/scene.h"

namespace rastray {

geometry::Torus read_torus(JsonFields& f);
geometry::Cylinder read_cylinder(JsonFields& f);
geometry::Capsule read_capsule(JsonFields& f);

}  // namespace rastray
