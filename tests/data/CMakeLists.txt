# Test data made at test time: DICOM series written with DCMTK (SyntheticDicom), and the scripts
# that compare the import with independent tools (pydicom, dcm2niix, nibabel, teem's unu).
find_package(DCMTK REQUIRED CONFIG)
add_library(tfd_synthetic_dicom STATIC SyntheticDicom.cpp SyntheticDicom.h)
target_link_libraries(tfd_synthetic_dicom PUBLIC Qt6::Core PRIVATE DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls DCMTK::ofstd)
# `tfd_make_dicom OUT` writes every case; `tfd_make_dicom --ct COLS ROWS SLICES OUT` a benchmark CT.
add_executable(tfd_make_dicom make_dicom.cpp)
target_link_libraries(tfd_make_dicom PRIVATE tfd_synthetic_dicom)

if(TFD_BUILD_APP AND TFD_BUILD_TESTS)

  # Python with pydicom, numpy, nibabel from Debian (/usr/bin/python3, not a pyenv shim).
  add_test(NAME test_dicom_vs_pydicom COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/pydicom_reference.py" "$<TARGET_FILE:tfdesigner-cli>")
  add_test(NAME test_dicom_vs_dcm2niix COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/compare_dcm2niix.py"
           "$<TARGET_FILE:tfdesigner-cli>" "$<TARGET_FILE:tfd_make_dicom>" "${CMAKE_BINARY_DIR}/test-output/dcm2niix")
  add_test(NAME test_formats_interop COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/interop.py" "$<TARGET_FILE:tfdesigner-cli>"
           "${CMAKE_BINARY_DIR}/test-output/interop")
  # Real scanner data (tests/data/real) against dcm2niix: mosaics, 12-bit, enhanced multi-frame, a CT.
  add_test(NAME test_real_dicom_vs_dcm2niix COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/compare_real_dcm2niix.py"
           "$<TARGET_FILE:tfdesigner-cli>" "${TFD_REAL_DATA}" "${CMAKE_BINARY_DIR}/test-output/real-dcm2niix")
  set_tests_properties(test_dicom_vs_pydicom test_dicom_vs_dcm2niix test_real_dicom_vs_dcm2niix test_formats_interop PROPERTIES LABELS data TIMEOUT 600
                       ENVIRONMENT "${TFD_TEST_ENVIRONMENT}")
endif()
