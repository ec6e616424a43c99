# Sources of the queries: one-shot (Chapter 2), sequences (Chapter 3), plans and their
# verification.
target_sources(tsep_core PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/query.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/limits.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/pair_rules.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/oneshot/oneshot_2d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/oneshot/oneshot_3d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sequence/dgraph_search.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sequence/dnode_construction.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sequence/difference_constraints.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sequence/visited_store.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sequence/goal_direction.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sequence/subproblems.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sequence/sequence_2d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sequence/disassemble_2d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sequence/scene_3d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sequence/sequence_3d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sequence/grid_search_3d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sequence/overlap.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/plan/group_bound.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/plan/verify_2d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/plan/verify_3d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/plan/svg_2d.cpp)
