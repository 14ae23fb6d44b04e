# SPDX-License-Identifier: MIT
# Exchange between fluid and bodies. Depends on both; neither depends on it.
add_library(hemosph_coupling INTERFACE)
target_include_directories(hemosph_coupling INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(hemosph_coupling INTERFACE hemosph_fluid hemosph_bodies)
