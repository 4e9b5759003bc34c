# client/: the operator CLI `ltlcg` (one source file per command group) and, with the service,
# the robot client and the load generator.
add_subdirectory(ltlcg)
