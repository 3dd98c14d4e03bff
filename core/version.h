// version.h: what a run was made with, for `paa --version` and the provenance of reports.
//
// version_line() is "paa 0.1.0 (commit 1a2b3c4d5e6f, Release build)": the project version of
// CMakeLists.txt, the git commit of the source tree at build time ("-dirty" when it had
// uncommitted changes, "unknown" outside a git checkout; cmake/build_info.cmake) and the
// CMake build type.
#pragma once

#include <string>

namespace paa {

const char* build_commit();    // generated at build time (cmake/build_info.cmake)
std::string version_number();  // "0.1.0"
std::string build_type();      // "Release", "RelWithDebInfo", ... ("unspecified" when none)
std::string version_line();

// The FNV-1a hash of the running program's bytes (/proc/self/exe, read once; "unknown" where
// it cannot be read): a resume key with it refuses the state of any other build.
const std::string& program_hash();

}  // namespace paa
