add_subdirectory(unboundedness)
add_subdirectory(oneshot)
