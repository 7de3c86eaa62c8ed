# common/: the runtime every service shares. Nothing here pulls in PCL, FCL, OMPL or OpenCV.

add_library(gc_core STATIC src/ids.cpp src/units.cpp src/hashing.cpp src/topics.cpp src/run_paths.cpp src/provenance.cpp src/files.cpp src/scene_store.cpp
  src/answered_journal.cpp src/injected_faults.cpp src/frame_roots.cpp src/dds_security.cpp src/lineage_keys.cpp
  src/signed_lineage.cpp src/cdr.cpp src/spans.cpp)
target_include_directories(gc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gc_core PUBLIC groundcell::idl_fast OpenSSL::Crypto)
add_library(groundcell::core ALIAS gc_core)

# MCAP files, written and read from the specification (zstd chunks, zlib's CRC-32)
find_package(zstd REQUIRED)
find_package(ZLIB REQUIRED)
add_library(gc_mcap STATIC src/mcap_writer.cpp src/mcap_reader.cpp src/recording.cpp)
target_link_libraries(gc_mcap PUBLIC gc_core PRIVATE zstd::libzstd_shared ZLIB::ZLIB)
add_library(groundcell::mcap ALIAS gc_mcap)

add_library(gc_config STATIC src/yaml_config.cpp src/cell_config.cpp src/pose_yaml.cpp src/asset_library.cpp src/scene_config.cpp src/frames_manifest.cpp src/spatial.cpp
  src/deadlines.cpp)
target_link_libraries(gc_config PUBLIC gc_core gc_qos yaml-cpp Eigen3::Eigen)
add_library(groundcell::config ALIAS gc_config)

add_library(gc_qos STATIC src/qos.cpp)
target_link_libraries(gc_qos PUBLIC gc_core PRIVATE ${TINYXML2_LIBRARY})
target_compile_definitions(gc_qos PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_library(groundcell::qos ALIAS gc_qos)

add_library(gc_bus STATIC src/bus.cpp src/memory_bus.cpp src/fastdds_bus.cpp src/heartbeats.cpp)
target_link_libraries(gc_bus PUBLIC gc_core gc_qos fastrtps Threads::Threads)
add_library(groundcell::bus ALIAS gc_bus)

add_library(gc_service STATIC src/service.cpp src/logging.cpp src/delay_line.cpp)
target_link_libraries(gc_service PUBLIC gc_bus spdlog::spdlog PRIVATE CLI11::CLI11)
add_library(groundcell::service ALIAS gc_service)

# Cyclone side of the QoS profiles (interop peers, tests); kept out of every service.
add_library(gc_cyclone_qos STATIC src/cyclone_qos.cpp)
target_link_libraries(gc_cyclone_qos PUBLIC gc_qos CycloneDDS::ddsc)
add_library(groundcell::cyclone_qos ALIAS gc_cyclone_qos)

add_executable(common_test test/provenance_test.cc
  test/ids_test.cc test/units_test.cc test/hashing_test.cc test/yaml_config_test.cc test/qos_test.cc
  test/memory_bus_test.cc test/service_test.cc test/logging_test.cc test/record_json_test.cc
  test/cell_config_test.cc test/asset_library_test.cc test/scene_config_test.cc test/deadlines_test.cc
  test/answered_journal_test.cc test/injected_faults_test.cc test/seen_ids_test.cc test/frame_roots_test.cc test/lineage_keys_test.cc
  test/signed_lineage_test.cc test/mcap_test.cc test/cdr_test.cc test/spans_test.cc)
target_link_libraries(common_test PRIVATE gc_service gc_config gc_mcap GTest::gtest_main)
target_include_directories(common_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(common_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(common_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

add_executable(cyclone_qos_test test/cyclone_qos_test.cc)
target_link_libraries(cyclone_qos_test PRIVATE gc_cyclone_qos GTest::gtest_main)
target_compile_definitions(cyclone_qos_test PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(cyclone_qos_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
