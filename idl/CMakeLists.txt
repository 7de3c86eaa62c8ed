# Record contracts. Types are generated at build time (never committed):
#  - fastddsgen  -> C++ types and PubSubTypes for Fast DDS   (build/idl/gcidl_fast)
#  - idlc        -> C types and topic descriptors for Cyclone (build/idl/gcidl_cyclone)
#  - gcidl.py    -> field-by-field JSON, fillers and the record-type registry for both
find_program(FASTDDSGEN fastddsgen REQUIRED)
find_program(IDLC idlc REQUIRED)

set(GC_IDL_NAMES types language scene pipeline ops)
set(GC_IDL_FILES)
foreach(n IN LISTS GC_IDL_NAMES)
  list(APPEND GC_IDL_FILES ${CMAKE_CURRENT_SOURCE_DIR}/${n}.idl)
endforeach()

set(fast_dir ${CMAKE_CURRENT_BINARY_DIR}/gcidl_fast)
set(cyc_dir ${CMAKE_CURRENT_BINARY_DIR}/gcidl_cyclone)
set(fast_srcs)
set(cyc_srcs)
foreach(n IN LISTS GC_IDL_NAMES)
  set(outs ${fast_dir}/${n}.cxx ${fast_dir}/${n}.h ${fast_dir}/${n}PubSubTypes.cxx ${fast_dir}/${n}PubSubTypes.h)
  add_custom_command(
    OUTPUT ${outs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${fast_dir}
    COMMAND ${FASTDDSGEN} -replace -d ${fast_dir} -I ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${n}.idl
    DEPENDS ${GC_IDL_FILES}
    COMMENT "fastddsgen ${n}.idl"
    VERBATIM)
  list(APPEND fast_srcs ${fast_dir}/${n}.cxx ${fast_dir}/${n}PubSubTypes.cxx)
  add_custom_command(
    OUTPUT ${cyc_dir}/${n}.c ${cyc_dir}/${n}.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${cyc_dir}
    COMMAND ${IDLC} -o ${cyc_dir} -I ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${n}.idl
    DEPENDS ${GC_IDL_FILES}
    COMMENT "idlc ${n}.idl"
    VERBATIM)
  list(APPEND cyc_srcs ${cyc_dir}/${n}.c)
endforeach()

set(gen_outs
  ${CMAKE_CURRENT_BINARY_DIR}/gc_records_enums.hpp
  ${CMAKE_CURRENT_BINARY_DIR}/gc_records_fast.hpp ${CMAKE_CURRENT_BINARY_DIR}/gc_records_fast.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/gc_records_cyclone.hpp ${CMAKE_CURRENT_BINARY_DIR}/gc_records_cyclone.cpp)
add_custom_command(
  OUTPUT ${gen_outs}
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/codegen/gcidl.py --out ${CMAKE_CURRENT_BINARY_DIR} ${GC_IDL_FILES}
  DEPENDS ${GC_IDL_FILES} ${PROJECT_SOURCE_DIR}/tools/codegen/gcidl.py
  COMMENT "gcidl.py: JSON, fillers and registry"
  VERBATIM)

# generated code is not ours to lint or warn about
set_source_files_properties(${fast_srcs} ${cyc_srcs} PROPERTIES COMPILE_OPTIONS "-w")

set(idl_text ${CMAKE_CURRENT_BINARY_DIR}/gc_idl_schemas.cpp)
add_custom_command(
  OUTPUT ${idl_text}
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/codegen/idl_schemas.py --out ${idl_text} ${GC_IDL_FILES}
  DEPENDS ${GC_IDL_FILES} ${PROJECT_SOURCE_DIR}/tools/codegen/idl_schemas.py ${PROJECT_SOURCE_DIR}/tools/codegen/gcidl.py
  COMMENT "idl_schemas.py: each record type's IDL text, for MCAP schemas"
  VERBATIM)

add_library(gc_idl_fast STATIC ${fast_srcs} ${CMAKE_CURRENT_BINARY_DIR}/gc_records_fast.cpp ${idl_text})
target_include_directories(gc_idl_fast PUBLIC ${CMAKE_CURRENT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/common/include)
target_link_libraries(gc_idl_fast PUBLIC fastcdr fastrtps nlohmann_json::nlohmann_json)
set_target_properties(gc_idl_fast PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(groundcell::idl_fast ALIAS gc_idl_fast)

add_library(gc_idl_cyclone STATIC ${cyc_srcs} ${CMAKE_CURRENT_BINARY_DIR}/gc_records_cyclone.cpp)
target_include_directories(gc_idl_cyclone PUBLIC ${CMAKE_CURRENT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/common/include)
target_link_libraries(gc_idl_cyclone PUBLIC CycloneDDS::ddsc nlohmann_json::nlohmann_json)
add_library(groundcell::idl_cyclone ALIAS gc_idl_cyclone)
