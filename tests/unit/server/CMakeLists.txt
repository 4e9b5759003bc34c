# Unit tests of the service layer (no network): durable records, the session store, the
# execution monitor, the cancel watcher, auth and status helpers.
if(TARGET ltlcg_server_lib)
  ltlcg_test(server_unit_tests
    SOURCES durable_file_test.cc session_store_test.cc execute_monitor_test.cc rpc_call_test.cc
      cancel_watcher_test.cc
    DEPS ltlcg_server_lib
    TIMEOUT 60)
endif()
