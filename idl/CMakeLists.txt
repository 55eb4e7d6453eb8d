# Generated code only: protobuf messages (sas_proto) and Fast DDS types (sas_dds_types).
# Produced at build time into the build tree, never committed. No project warnings here.

# --- protobuf -----------------------------------------------------------------------------
add_library(sas_proto ${CMAKE_CURRENT_SOURCE_DIR}/vessel_config.proto
                      ${CMAKE_CURRENT_SOURCE_DIR}/hydro_database.proto
                      ${CMAKE_CURRENT_SOURCE_DIR}/polar_database.proto
                      ${CMAKE_CURRENT_SOURCE_DIR}/polar_campaign.proto
                      ${CMAKE_CURRENT_SOURCE_DIR}/service_config.proto
                      ${CMAKE_CURRENT_SOURCE_DIR}/service_state.proto)
add_library(sas::proto ALIAS sas_proto)
set(SAS_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/proto)
file(MAKE_DIRECTORY ${SAS_PROTO_OUT})
protobuf_generate(TARGET sas_proto LANGUAGE cpp
                  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${SAS_PROTO_OUT}
                  APPEND_PATH)
target_include_directories(sas_proto PUBLIC ${SAS_PROTO_OUT})
target_link_libraries(sas_proto PUBLIC protobuf::libprotobuf)
# Every .pb.cc defines the same file-local tables: they cannot share a unity translation unit.
set_target_properties(sas_proto PROPERTIES UNITY_BUILD OFF)

# --- Fast DDS (fastddsgen) ----------------------------------------------------------------
set(SAS_IDL_FILES nav_state attitude wave_spectrum loading_condition roll_risk polar_lookup alert
                  parametric_roll_detection
                  alert_command service_health sim_clock)
set(SAS_DDS_OUT ${CMAKE_CURRENT_BINARY_DIR}/dds)
set(SAS_DDS_TMP ${CMAKE_CURRENT_BINARY_DIR}/dds_tmp)
file(MAKE_DIRECTORY ${SAS_DDS_OUT}/sas/dds ${SAS_DDS_TMP})
# One fastddsgen run for all the files: each run starts a Java VM (about 2 s), and runs one after
# another would hold up every target that includes a generated header.
set(SAS_DDS_SOURCES)
set(SAS_DDS_HEADERS)
set(SAS_IDL_PATHS)
foreach(idl IN LISTS SAS_IDL_FILES)
  list(APPEND SAS_DDS_SOURCES ${SAS_DDS_OUT}/sas/dds/${idl}.cxx
       ${SAS_DDS_OUT}/sas/dds/${idl}PubSubTypes.cxx)
  list(APPEND SAS_DDS_HEADERS ${SAS_DDS_OUT}/sas/dds/${idl}.h ${SAS_DDS_OUT}/sas/dds/${idl}PubSubTypes.h)
  list(APPEND SAS_IDL_PATHS ${CMAKE_CURRENT_SOURCE_DIR}/${idl}.idl)
endforeach()
add_custom_command(
  OUTPUT ${SAS_DDS_SOURCES} ${SAS_DDS_HEADERS}
  COMMAND fastddsgen -replace -t ${SAS_DDS_TMP} -d ${SAS_DDS_OUT}/sas/dds ${SAS_IDL_PATHS}
          > ${SAS_DDS_TMP}/fastddsgen.log
  DEPENDS ${SAS_IDL_PATHS}
  COMMENT "fastddsgen ${SAS_IDL_FILES}"
  VERBATIM)
add_library(sas_dds_types ${SAS_DDS_SOURCES})
add_library(sas::dds_types ALIAS sas_dds_types)
target_include_directories(sas_dds_types PUBLIC ${SAS_DDS_OUT} ${SAS_DDS_OUT}/sas/dds)
target_link_libraries(sas_dds_types PUBLIC fastrtps fastcdr)
