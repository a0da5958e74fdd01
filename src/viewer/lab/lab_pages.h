// The lab's pages, one factory each, in the lecture's order (kLabPages in viewer.h lists their names).
#pragma once
#include <memory>

#include "viewer/lab/lab_page.h"

namespace rastray::viewer {

std::unique_ptr<LabPage> make_interval_page();
std::unique_ptr<LabPage> make_lineline_page();
std::unique_ptr<LabPage> make_earcut_page();
std::unique_ptr<LabPage> make_tritri2d_page();
std::unique_ptr<LabPage> make_rayplane_page();
std::unique_ptr<LabPage> make_raytri_page();
std::unique_ptr<LabPage> make_raysphere_page();
std::unique_ptr<LabPage> make_raybox_page();
std::unique_ptr<LabPage> make_raytorus_page();
std::unique_ptr<LabPage> make_planeplane_page();
std::unique_ptr<LabPage> make_tritri3d_page();
std::unique_ptr<LabPage> make_boxbox_page();
std::unique_ptr<LabPage> make_spheresphere_page();
std::unique_ptr<LabPage> make_tetra_page();
std::unique_ptr<LabPage> make_polyhedron_page();
std::unique_ptr<LabPage> make_concave_page();
std::unique_ptr<LabPage> make_capsule_page();
std::unique_ptr<LabPage> make_bounds_page();

}  // namespace rastray::viewer
