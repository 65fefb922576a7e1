# Pure logic libraries, one folder each with its own CMakeLists.txt: no DDS in any of them
# except `dds`, the thin middleware layer. Folders are picked up automatically.
file(GLOB USV_SUBDIRS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *)
list(SORT USV_SUBDIRS)
foreach(dir ${USV_SUBDIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
