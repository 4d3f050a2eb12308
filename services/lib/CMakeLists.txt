# ddsbot's libraries, each a target ddsbot::<name>, in layer order: a library
# links only those above it. tests/architecture checks that the includes
# keep to this order.
#
#   core            pure: models, control, estimation, odometry, clocks
#   uno_protocol    the Uno's wire protocol (header-only, from firmware/)
#   uno_link        pure: the host's side of that link (session, stamps, commands)
#   dds             the thin Fast DDS layer (participant, QoS, readers, writers)
#   config          the declaration tables and the YAML validator
#   recording_files recorded runs as files (TSV, MAT)
#   mcap            the MCAP format: a streaming writer, a reader
#   foxglove        pure: the Foxglove WebSocket protocol as bytes, a client's session
#   identification  pure: system identification, controller design, prediction
#   figures         the figures of a recording (gnuplot, HTML)
#   node            the node runtime: one lifecycle, NodeIo, topics, conversions
add_subdirectory(core)
add_subdirectory(uno_protocol)
add_subdirectory(uno_link)
add_subdirectory(dds)
add_subdirectory(config)
add_subdirectory(recording_files)
add_subdirectory(mcap)
add_subdirectory(foxglove)
add_subdirectory(identification)
add_subdirectory(figures)
add_subdirectory(node)
