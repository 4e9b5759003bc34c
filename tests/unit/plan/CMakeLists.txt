# Unit and property tests of core/plan (search rules, heuristic consistency, diagnoses,
# waypoints, the randomised A* vs product Dijkstra comparison, and the benchmark's own
# cross-checks).
ltlcg_test(plan_test
  SOURCES
    plan_test_util.cc
    grid_graph_test.cc
    cell_letters_test.cc
    cost_to_go_field_test.cc
    waypoints_test.cc
    planner_rules_test.cc
    diagnosis_test.cc
    heuristic_test.cc
    region_potentials_test.cc
    random_plan_test.cc
    memory_policy_test.cc
    planning_dfa_cache_test.cc
    safe_components_test.cc
    radix_heap_test.cc
    search_key_test.cc
    benchmark_suite_test.cc
  DEPS ltlcg_plan ltlcg_map ltlcg_automaton ltlcg_ltl
  LABELS unit
  TIMEOUT 120)

# The GameTraversalBenchmark runner lives in core/eval (ltlcg_eval).
if(TARGET ltlcg_eval)
  ltlcg_test(gtb_test SOURCES gtb_test.cc DEPS ltlcg_eval ltlcg_plan LABELS unit TIMEOUT 120)
endif()
