# Services and their DDS adapters: the shared DDS helpers (participants, QoS, topic names) and
# the onboard roll advisor (services/roll_advisor, issue 8).
add_subdirectory(dds_common)
add_subdirectory(roll_advisor)
add_subdirectory(voyage_tools)  # recorder, replayer, voyage generator (issue 9)
add_subdirectory(bridge_display)  # the bridge alert feed's logic (sas bridge, issue 9)
add_subdirectory(hil_rig)  # the hardware-in-the-loop rig (sas hil, issue 9)
