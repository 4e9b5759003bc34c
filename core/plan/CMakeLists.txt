# core/plan: optimal LTL path planning on the product of the motion graph and the planning
# automaton (paper IV-C). OMPL-like: problem (product_problem.h), planners (product_search.h,
# grid_search.h), heuristic (ltl_heuristic.h), result post-processing (waypoints.h,
# diagnosis.h, path_check.h), and the facade used by everything else (task_planner.h).
ltlcg_library(ltlcg_plan
  SOURCES
    grid_graph.cc
    safe_components.cc
    letter_classes.cc
    cell_letters.cc
    product_problem.cc
    cost_to_go_field.cc
    region_potentials.cc
    ltl_heuristic.cc
    product_search.cc
    grid_search.cc
    waypoints.cc
    path_check.cc
    diagnosis.cc
    planning_dfa_cache.cc
    task_planner.cc
    benchmark_suite.cc
    memory_policy.cc
  DEPS ltlcg_map ltlcg_automaton ltlcg_ltl absl::flat_hash_map absl::flat_hash_set absl::status absl::statusor
    absl::strings nlohmann_json::nlohmann_json)
