# core/map: semantic occupancy grids (paper Definition 1), their labels (Definition 3), safety
# margins, the map interchange JSON and the importers (ROS map_server, OctoMap, labelled point
# clouds, 3D -> 2D projection of paper IV-A).
ltlcg_library(ltlcg_map
  SOURCES
    semantic_grid.cc
    map_json.cc
    distance_transform.cc
    labels.cc
    safety.cc
    pnm.cc
    class_table.cc
    ros_map.cc
    projection.cc
    octomap_import.cc
    semantic_octree.cc
    load.cc
  DEPS
    absl::flat_hash_map absl::flat_hash_set absl::status absl::statusor absl::strings
    nlohmann_json::nlohmann_json yaml-cpp octomap::octomap)
