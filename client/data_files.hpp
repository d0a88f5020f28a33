#pragma once
// Where aquapool's data files are (the Cyclone DDS configs, the example room, the
// scenes): in `share/aquapool/` of the tree the running binary belongs to, found from
// the binary's own path, so an installed tree (`/usr/bin/aquapoold` and
// `/usr/share/aquapool/`) and a build tree (`build/bin/`, `build/tests/dds/` and
// `build/share/aquapool/`, where CMake copies them) work alike and no binary carries
// a path of the source tree it was built from. $AQUAPOOL_DATA_DIR, when set, is used
// instead (a tree moved after installing).
//
// The layout under it mirrors the source tree's: deploy/cyclonedds-loopback.xml,
// deploy/aqua-room.json, scenes/fan.json, ...

#include <filesystem>
#include <string_view>

namespace aquapool::client {

// The data directory. Throws std::runtime_error naming where it looked.
std::filesystem::path data_dir();

// data_dir() / relative, which must exist. Throws std::runtime_error naming the path.
std::filesystem::path data_file(std::string_view relative);

}  // namespace aquapool::client
