# Services and their DDS adapters: the shared DDS helpers (participants, QoS, topic names) and
# the onboard roll advisor (services/roll_advisor, issue 8).
# The services and the CLI are glue around the physics libraries and run no hot loop of their
# own: -O2 compiles them in about half the time of the libraries' -O3.
add_compile_options($<$<CONFIG:Release>:-O2>)
add_subdirectory(dds_common)
add_subdirectory(roll_advisor)
add_subdirectory(voyage_tools)  # recorder, replayer, voyage generator (issue 9)
add_subdirectory(bridge_display)  # the bridge alert feed's logic (sas bridge, issue 9)
add_subdirectory(bridge_web)  # the bridge web display (sas bridge --web, issue 23)
add_subdirectory(hil_rig)  # the hardware-in-the-loop rig (sas hil, issue 9)
