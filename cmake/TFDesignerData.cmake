# Real scans the tests and benchmarks read. The clone carries its own (tests/data/real: a Philips head CT and
# dcm2niix's DICOM validation sets, with their licences); mricron's ch2 MRI and pydicom's test files
# come from Debian packages that scripts/deps --test installs. A test whose file is missing fails
# with the path and the package: nothing skips.
set(TFD_REAL_DATA "${PROJECT_SOURCE_DIR}/tests/data/real")
set(TFD_CH2 "/usr/share/mricron/templates/ch2.nii.gz" CACHE FILEPATH "mricron's ch2 T1 MRI (Debian: mricron-data)")
set(TFD_PYDICOM_TEST_FILES "/usr/lib/python3/dist-packages/pydicom/data/test_files" CACHE PATH
  "pydicom's test files (Debian: python3-pydicom)")
# The same paths for C++ sources that read them (tests, benchmarks), through tests/support/TestData.h.
set(TFD_DATA_DEFINITIONS TFD_REAL_DATA="${TFD_REAL_DATA}" TFD_CH2="${TFD_CH2}" TFD_PYDICOM_TEST_FILES="${TFD_PYDICOM_TEST_FILES}")
