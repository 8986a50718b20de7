# Desktop integration and the Debian packages: "tfdesigner" (app, CLI, plugins, desktop file,
# icons, MIME type) and "tfdesigner-dev" (SDK headers, CMake package, tfd_add_plugin).
install(FILES tfdesigner.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT runtime)
install(FILES tfdesigner-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME tfdesigner.xml COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/tfdesigner.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT runtime)
foreach(size 16 32 48 64 128 256)
  install(FILES icons/tfdesigner-${size}.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
          RENAME tfdesigner.png COMPONENT runtime)
endforeach()

# The SDK's API reference, generated from the headers -dev installs (Doxygen, Debian's package),
# shipped in -dev as share/doc/tfdesigner-dev/html.
find_package(Doxygen 1.9)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME "TF Designer SDK")
  set(DOXYGEN_PROJECT_NUMBER "${PROJECT_VERSION}")
  set(DOXYGEN_PROJECT_BRIEF "The plugin SDK: model, render contract, plugin contract")
  set(DOXYGEN_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/sdk-docs")
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_EXTRACT_ALL YES)
  set(DOXYGEN_HIDE_UNDOC_RELATIONS NO)
  set(DOXYGEN_QUIET YES)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)
  set(DOXYGEN_STRIP_FROM_PATH "${PROJECT_SOURCE_DIR}/core/sdk/include")
  set(DOXYGEN_USE_MDFILE_AS_MAINPAGE "${PROJECT_SOURCE_DIR}/docs/PLUGINS.md")
  set(DOXYGEN_MACRO_EXPANSION YES)
  set(DOXYGEN_PREDEFINED "TFCORE_EXPORT=" "Q_OBJECT=" "Q_DECLARE_TR_FUNCTIONS(x)=")
  file(GLOB tfd_sdk_headers "${PROJECT_SOURCE_DIR}/core/sdk/include/tfd/*.h")
  doxygen_add_docs(tfd_sdk_docs ${tfd_sdk_headers} "${PROJECT_SOURCE_DIR}/docs/PLUGINS.md" ALL
                   COMMENT "The SDK's API reference (Doxygen)")
  install(DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/sdk-docs/html/" DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/tfdesigner-dev/html" COMPONENT dev)
else()
  message(WARNING "Doxygen not found: the -dev package will not hold the SDK's API reference (scripts/deps installs it)")
endif()

# What Debian asks of every package: the copyright file (packaging/debian/copyright, DEP-5; the
# licence is LICENSE at the top), a changelog, manual pages for the programs, compressed with
# gzip -9n (no name, no time: the same bytes on every build); AppStream metadata; the lintian
# overrides, each justified in the file.
function(tfd_gzip source target)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${source}")
  execute_process(COMMAND gzip -9nc "${source}" OUTPUT_FILE "${target}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "gzip ${source} failed")
  endif()
endfunction()
set(tfd_debian "${PROJECT_SOURCE_DIR}/packaging/debian")
tfd_gzip("${tfd_debian}/changelog" "${CMAKE_CURRENT_BINARY_DIR}/changelog.gz")
foreach(page tfdesigner tfdesigner-cli)
  tfd_gzip("${CMAKE_CURRENT_SOURCE_DIR}/man/${page}.1" "${CMAKE_CURRENT_BINARY_DIR}/${page}.1.gz")
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/${page}.1.gz" DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
endforeach()
foreach(package_component tfdesigner:runtime tfdesigner-dev:dev)
  string(REPLACE ":" ";" pair "${package_component}")
  list(GET pair 0 package)
  list(GET pair 1 component)
  install(FILES "${tfd_debian}/copyright" "${CMAKE_CURRENT_BINARY_DIR}/changelog.gz" DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${package}
          COMPONENT ${component})
endforeach()
# The user guide and the guides it links to, with their screenshots: Help > User Guide shows them.
file(GLOB tfd_user_docs "${PROJECT_SOURCE_DIR}/docs/*.md")
install(FILES ${tfd_user_docs} DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/tfdesigner COMPONENT runtime)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/docs/screenshots" DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/tfdesigner COMPONENT runtime)
install(FILES "${tfd_debian}/tfdesigner.lintian-overrides" DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides RENAME tfdesigner
        COMPONENT runtime)
install(FILES org.tfdesigner.TFDesigner.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT runtime)

set(CPACK_PACKAGE_NAME tfdesigner)
set(CPACK_PACKAGE_VENDOR "TF Designer developers")
set(CPACK_PACKAGE_CONTACT "TF Designer developers <dev@tfdesigner.org>")
# Packages install under /usr whatever the build's prefix (a plain configure's is /usr/local,
# where no desktop looks for the desktop file and icons).
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_STRIP_FILES ON)
set(CPACK_RESOURCE_FILE_LICENSE "${PROJECT_SOURCE_DIR}/LICENSE")
set(CPACK_GENERATOR DEB)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME tfdesigner)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
set(CPACK_DEBIAN_DEV_PACKAGE_NAME tfdesigner-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
# Library dependencies come from dpkg-shlibdeps; the -dev package needs the runtime and Qt's
# development files (its CMake package finds Qt6).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# libtfcore and the other core libraries: shlibs (versioned with the package) and the ldconfig
# trigger.
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY "=")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_CONTROL_EXTRA "${tfd_debian}/triggers")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}" "${TFD_PRIVATE_LIB_OUTPUT_DIR}")
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "tfdesigner (= ${PROJECT_VERSION}), qt6-base-dev")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
# The first line is each package's synopsis. CPack's DEB generator puts the package summary in
# front of a component's description unless the summary is CPack's own default, so it is set to
# that default here (the same synopsis on both packages, repeated as the extended description's
# first line, is what lintian rejected). Lines of at most 79 characters.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${CMAKE_PROJECT_NAME} built using CMake")
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION "transfer-function designer for direct volume rendering
TF Designer opens CT, MRI and simulation volumes (DICOM, NRRD, MetaImage,
NIfTI, VTK, raw) and helps design transfer functions: a gallery generated by
boundary emphasis and evolved by picking parents, a manual editor, 2D transfer
functions, a persistent history tree, and self-organizing maps for
multi-attribute data.")
set(CPACK_DEBIAN_DEV_DESCRIPTION "SDK for TF Designer plugins
Headers, the CMake package (find_package(TFDesigner): TFDesigner::core,
tfd_add_plugin) and the API reference (share/doc/tfdesigner-dev/html) for
building TF Designer plugins out of tree.")
include(CPack)
