# Test data made at test time: DICOM series written with DCMTK (SyntheticDicom), and the scripts
# that compare the import with independent tools (pydicom, dcm2niix, nibabel, teem's unu).
find_package(DCMTK REQUIRED CONFIG)
add_library(tfd_synthetic_dicom STATIC SyntheticDicom.cpp SyntheticDicom.h)
target_link_libraries(tfd_synthetic_dicom PUBLIC Qt6::Core PRIVATE DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls DCMTK::ofstd)
# `tfd_make_dicom OUT` writes every case; `tfd_make_dicom --ct COLS ROWS SLICES OUT` a benchmark CT.
add_executable(tfd_make_dicom make_dicom.cpp)
target_link_libraries(tfd_make_dicom PRIVATE tfd_synthetic_dicom)
