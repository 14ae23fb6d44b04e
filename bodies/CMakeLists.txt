# SPDX-License-Identifier: MIT
# What the fluid touches: walls (dynamic boundary particles), later soft cells (Bullet) and porous
# matrices. Bullet (double precision) is linked here and nowhere else.
add_library(hemosph_bodies INTERFACE)
target_include_directories(hemosph_bodies INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(hemosph_bodies INTERFACE Eigen3::Eigen PkgConfig::BULLET)
