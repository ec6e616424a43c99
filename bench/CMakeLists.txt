add_subdirectory(unboundedness)
add_subdirectory(oneshot)
add_subdirectory(difference)
add_subdirectory(sequence)
