# The OpenGL reference renderer (Mesa's llvmpipe through OSMesa) that
# texrender's images are compared with.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_executable(texkit_glref glref.cpp)
target_link_libraries(texkit_glref PRIVATE texkit::texkit OpenImageIO::OpenImageIO PkgConfig::OSMESA)
texkit_target_settings(texkit_glref)

# The supersampled truth of a mirror sphere's reflection, and the error of
# texrender's and llvmpipe's images against it (reflection_truth.h).
add_executable(texkit_reflection_truth reflection_truth.cpp)
target_link_libraries(texkit_reflection_truth PRIVATE texkit::texkit OpenImageIO::OpenImageIO)
texkit_target_settings(texkit_reflection_truth)

# The truth of a rough sphere lit by its environment, and the PSNR of
# texrender's images against it (issue 23).
add_executable(texkit_ibl_truth ibl_truth.cpp)
target_link_libraries(texkit_ibl_truth PRIVATE texkit::texkit OpenImageIO::OpenImageIO)
texkit_target_settings(texkit_ibl_truth)

# A GPU texture's levels as texkit decodes them, written as an OpenEXR
# pyramid: what texrender's KTX2 and DDS assets are compared with (issue 24).
add_executable(texkit_gpu_decode gpu_decode.cpp)
target_link_libraries(texkit_gpu_decode PRIVATE texkit::texkit)
texkit_target_settings(texkit_gpu_decode)
