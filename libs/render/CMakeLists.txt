# The live robot's cameras: the scene as geometry (pure) and its offscreen OpenGL rendering
# through EGL (Mesa's surfaceless platform; llvmpipe where there is no GPU), and PNG encoding.
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PNG REQUIRED)
add_library(evogait_render src/scene.cpp src/renderer.cpp)
target_include_directories(evogait_render PUBLIC include)
target_link_libraries(evogait_render PUBLIC evogait_robot PRIVATE OpenGL::OpenGL OpenGL::EGL PNG::PNG)
evogait_target_defaults(evogait_render)
