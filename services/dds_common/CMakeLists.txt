# Small shared DDS library of the services and DDS tools: participants that stay on shared memory
# or loopback (or follow a ship XML profile), QoS per topic class, topic names, and a domain-id
# lock for tests. Links Fast DDS; the physics libraries never see it.
add_library(sas_dds_common src/participant_factory.cpp src/topic_qos.cpp src/domain_id_lock.cpp
                           src/security.cpp src/security_events.cpp)
add_library(sas::dds_common ALIAS sas_dds_common)
target_include_directories(sas_dds_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sas_dds_common PUBLIC fastrtps fastcdr PRIVATE sas::core spdlog::spdlog sas_warnings)
