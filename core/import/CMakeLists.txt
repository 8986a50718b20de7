# libtfimport: volumes from files and folders, and back. DCMTK (parser, functional groups,
# segmentations, image stage, JPEG, JPEG-LS and RLE decoders), Debian's nifti2 and zlib stay private to it.
find_package(ZLIB REQUIRED)
find_package(DCMTK REQUIRED CONFIG)
find_library(TFD_NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(TFD_ZNZ_LIBRARY znz REQUIRED)
find_path(TFD_NIFTI_INCLUDE nifti/nifti2_io.h REQUIRED)
tfd_core_library(tfimport
  PUBLIC_HEADERS include/tfd/DicomImport.h include/tfd/LabelMapIO.h include/tfd/SamplePhantom.h include/tfd/VolumeIO.h
  SOURCES
    src/DicomHeader.cpp src/DicomHeader.h
    src/DicomLoad.cpp
    src/DicomScan.cpp
    src/DicomSegmentation.cpp src/DicomSegmentation.h
    src/LabelMapIO.cpp
    src/MemoryCheck.cpp src/MemoryCheck.h
    src/NiftiIO.cpp
    src/ReaderSupport.h
    src/ReducedRead.cpp src/ReducedRead.h
    src/ResearchFormats.cpp src/ResearchFormats.h src/VtkFormats.cpp src/VtkFormats.h
    src/SamplePhantom.cpp
    src/VolumeIO.cpp
    src/VolumeWriters.cpp)
target_include_directories(tfimport SYSTEM PRIVATE ${TFD_NIFTI_INCLUDE} ${TFD_NIFTI_INCLUDE}/nifti)
target_link_libraries(tfimport PUBLIC tfcore PRIVATE Threads::Threads ZLIB::ZLIB
  DCMTK::dcmdata DCMTK::dcmfg DCMTK::dcmiod DCMTK::dcmseg DCMTK::dcmimgle DCMTK::dcmimage DCMTK::dcmjpeg DCMTK::dcmjpls DCMTK::ofstd DCMTK::oflog
  ${TFD_NIFTI2_LIBRARY} ${TFD_ZNZ_LIBRARY})
install(TARGETS tfimport LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_SKIP)
