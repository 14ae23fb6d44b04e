# SPDX-License-Identifier: MIT
# What the fluid touches: walls (dynamic boundary particles), soft cells (Bullet) and porous
# matrices. Bullet (double precision) is linked here and nowhere else.
add_library(hemosph_bodies STATIC
  cells/membrane_mesh.cpp cells/evans_fung_1972.cpp cells/wlc_pow_spring.cpp cells/dihedral_bending.cpp
  cells/area_conservation.cpp cells/volume_conservation.cpp cells/bullet_membrane_forces.cpp
  cells/red_blood_cell.cpp cells/optical_tweezers.cpp cells/cell_contact.cpp cells/cell_population.cpp cells/growth_packing.cpp
  rigid/rigid_body.cpp porous/overlapping_grains.cpp)
target_include_directories(hemosph_bodies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hemosph_bodies PUBLIC Eigen3::Eigen PkgConfig::BULLET OpenMP::OpenMP_CXX)
# Bullet's own templates (btAlignedObjectArray, instantiated in our files) trip GCC 12's
# -Wmaybe-uninitialized; the warning is in Bullet's code, not ours.
target_compile_options(hemosph_bodies PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
