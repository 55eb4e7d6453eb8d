# NMEA 0183 / IEC 61162-450 parsing (issue 9): framing, checksums, talkers, the heading, speed
# and wave-radar sentences, 450 datagrams and the merge into one navigation state. Pure: no I/O,
# no DDS, no logging; time is an argument. Links sas::core only.
file(GLOB SAS_NMEA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(sas_nmea ${SAS_NMEA_SOURCES})
add_library(sas::nmea ALIAS sas_nmea)
target_include_directories(sas_nmea PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sas_nmea PUBLIC sas::core PRIVATE sas_warnings)
