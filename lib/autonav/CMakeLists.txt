# SPDX-License-Identifier: MIT
# Stages in dependency order: each may use only the ones above it.
add_subdirectory(core)
add_subdirectory(grid)
add_subdirectory(io)
add_subdirectory(app)
add_subdirectory(analyze)
add_subdirectory(smt)
add_subdirectory(check)
add_subdirectory(plan)
add_subdirectory(render)
add_subdirectory(sim)
add_subdirectory(localize)
add_subdirectory(slam)
add_subdirectory(eval)

add_library(autonav INTERFACE)
get_property(modules GLOBAL PROPERTY AUTONAV_MODULES)
target_link_libraries(autonav INTERFACE ${modules})
