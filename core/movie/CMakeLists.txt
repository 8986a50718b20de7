# libtfmovie: movies of the volume (turntables, clipping-plane sweeps, walks through history
# nodes) rendered by the CPU reference renderer and encoded with FFmpeg's libraries (Debian's
# libavcodec/libavformat: H.264 through libx264 in MP4, VP9 through libvpx in WebM) or written as
# numbered PNGs. FFmpeg stays private to it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TFD_FFMPEG REQUIRED IMPORTED_TARGET GLOBAL libavcodec libavformat libavutil libswscale)
tfd_core_library(tfmovie
  PUBLIC_HEADERS include/tfd/Movie.h include/tfd/MovieWriter.h
  SOURCES src/Movie.cpp src/MovieWriter.cpp)
target_link_libraries(tfmovie PUBLIC tfrender PRIVATE Threads::Threads PkgConfig::TFD_FFMPEG)
install(TARGETS tfmovie LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_SKIP)
