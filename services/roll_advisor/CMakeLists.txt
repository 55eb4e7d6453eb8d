# The onboard roll advisor: DDS edge, input validation and store, service loop, configuration.
# The risk evaluation itself comes from libs/risk through the RiskEvaluator / AlertLogic
# interfaces (sas/roll_advisor/risk_evaluator.h).
add_library(sas_roll_advisor src/clock.cpp src/inputs.cpp src/conversions.cpp
                             src/input_store.cpp src/service_config.cpp src/roll_advisor.cpp
                             src/dds_node.cpp src/durable_state.cpp
                             src/durable_state_recorder.cpp src/roll_advisor_restore.cpp
                             src/attitude_monitor.cpp src/outputs_v2_conversions.cpp
                             src/roll_offset_watch.cpp src/alert_stations.cpp
                             src/participant_directory.cpp)
add_library(sas::roll_advisor ALIAS sas_roll_advisor)
target_include_directories(sas_roll_advisor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sas_roll_advisor PUBLIC sas::dds_types sas::dds_common sas::core sas::monitor
                                       PRIVATE sas::io sas_proto spdlog::spdlog ZLIB::ZLIB sas_warnings)

add_executable(roll_advisor src/main.cpp)
target_link_libraries(roll_advisor PRIVATE sas::roll_advisor sas::dds_common sas::core sas::io CLI11::CLI11
                                           spdlog::spdlog sas_warnings)

# The bridge alert logic on libs/risk, when that library is built.
if(TARGET sas::risk)
  target_sources(sas_roll_advisor PRIVATE src/risk_alert_logic.cpp src/risk_engine_evaluator.cpp
                                          src/ship_model_source.cpp src/polar_guidance.cpp
                                          src/polar_lookup_evaluator.cpp src/risk_wiring.cpp
                                          src/risk_alert_logic_restore.cpp)
  target_link_libraries(sas_roll_advisor PUBLIC sas::risk sas::io)
  target_compile_definitions(sas_roll_advisor PUBLIC SAS_HAVE_RISK=1)
endif()
