# sds_render — the one Cairo renderer (canvas.h: surface and context owned together,
# written as PNG, SVG or PDF), shared by the D-A converter's pictures and the model's plots;
# annotate.h: a picture's caption, axis names and scale in a margin around it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(sds_render canvas.h canvas.cpp annotate.h annotate.cpp)
target_include_directories(sds_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sds_render PUBLIC PkgConfig::CAIRO PRIVATE sds_warnings)

# sds_pictures — the D-A converter's plotter and oscilloscope pictures drawn on the
# canvas: the io::PictureWriter that the application and the reproduction install.
add_library(sds_pictures pictures.h pictures.cpp)
target_link_libraries(sds_pictures PUBLIC sds_devices sds_render PRIVATE sds_warnings)
