add_executable(lesson lesson.c)
target_link_libraries(lesson PRIVATE ilumina m)
