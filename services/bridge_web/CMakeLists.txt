# The bridge web display (`sas bridge --web`, issue 23).
# sas::bridge_web_core: the page's state and JSON (page_json, bridge_page) and the HTTP +
# WebSocket server (Boost.Beast, header-only from Debian's libboost-dev). No DDS.
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
add_library(sas_bridge_web_core src/page_json.cpp src/bridge_page.cpp src/web_server.cpp)
add_library(sas::bridge_web_core ALIAS sas_bridge_web_core)
target_include_directories(sas_bridge_web_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sas_bridge_web_core PUBLIC sas::bridge_display sas::io
                      PRIVATE Boost::headers Threads::Threads protobuf::libprotobuf sas_warnings)
# Beast's error codes without the compiled Boost.System (header-only in 1.74).
target_compile_definitions(sas_bridge_web_core PRIVATE BOOST_ERROR_CODE_HEADER_ONLY)

# sas::bridge_web: the service, the bridge's DDS link (sas::bridge_link) feeding the page.
add_library(sas_bridge_web src/bridge_web_service.cpp)
add_library(sas::bridge_web ALIAS sas_bridge_web)
target_link_libraries(sas_bridge_web PUBLIC sas::bridge_web_core sas::bridge_link
                      PRIVATE sas_warnings)
# The page's own files (HTML, CSS, JavaScript) are served from the source tree by default.
target_compile_definitions(sas_bridge_web PRIVATE
                           SAS_BRIDGE_WEB_PAGE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/web")
