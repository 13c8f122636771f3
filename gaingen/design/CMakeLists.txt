# srpctl::gaingen — the design pipeline: mission -> gains, fixed-point tables, emitted header and report.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
add_library(srpctl_gaingen STATIC src/design.cpp src/design_variants.cpp src/quantize.cpp src/design_model_run.cpp src/emit_header.cpp src/emit_c_entry.cpp src/emit_all.cpp src/stored_tables.cpp src/emit_json.cpp src/sha256.cpp
            src/loop_report.cpp src/loop_report_json.cpp src/json_writer.cpp src/table_layout.cpp src/guidance_table.cpp)
add_library(srpctl::gaingen ALIAS srpctl_gaingen)
target_include_directories(srpctl_gaingen PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
# srpctl::firmware is public: emit.hpp includes its srpctl/version.hpp.
target_link_libraries(srpctl_gaingen PUBLIC srpctl::mission srpctl::control srpctl::placement srpctl::analysis Eigen3::Eigen
                      srpctl::firmware PRIVATE nlohmann_json::nlohmann_json)
srpctl_host_target(srpctl_gaingen DESIGN_NUMERICS)
