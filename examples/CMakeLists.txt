add_executable(lesson lesson.c)
target_link_libraries(lesson PRIVATE ilumina m)

# The gallery needs libpng; without it only the text walkthrough is built.
if(PNG_FOUND)
  add_executable(gallery gallery.c)
  target_link_libraries(gallery PRIVATE ilumina PNG::PNG m)
endif()
