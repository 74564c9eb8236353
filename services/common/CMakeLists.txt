# Header-only pieces the service executables share.
add_library(evogait_service INTERFACE)
target_include_directories(evogait_service INTERFACE include)
target_link_libraries(evogait_service INTERFACE evogait_common)
