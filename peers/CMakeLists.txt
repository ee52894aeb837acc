# Other identifiers the suite runs beside the reference (built in; external ones are commands).
add_subdirectory(slicot)
