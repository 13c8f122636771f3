# Robust multi-input pole placement (KNV 1985 / Tits & Yang 1996), with controllability staircase.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(srpctl_placement src/place.cpp src/eigenstructure.cpp)
add_library(srpctl::placement ALIAS srpctl_placement)
target_include_directories(srpctl_placement PUBLIC include PRIVATE src)
target_link_libraries(srpctl_placement PUBLIC srpctl::control Eigen3::Eigen)
srpctl_host_target(srpctl_placement DESIGN_NUMERICS)
