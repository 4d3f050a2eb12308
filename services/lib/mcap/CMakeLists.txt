# MCAP (mcap.dev/spec): a streaming writer and a front-to-back reader of the
# records ddsbot records. No MCAP library is packaged in Debian 12; the
# format is a short public specification. Pure apart from file reading; zstd
# compresses the chunks, zlib's crc32 checks them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(ZLIB REQUIRED)

add_library(ddsbot_mcap STATIC
  src/writer.cpp
  src/reader.cpp)
add_library(ddsbot::mcap ALIAS ddsbot_mcap)
target_include_directories(ddsbot_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ddsbot_mcap PRIVATE PkgConfig::ZSTD ZLIB::ZLIB)
ddsbot_warnings(ddsbot_mcap)
