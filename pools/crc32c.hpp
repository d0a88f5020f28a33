#pragma once
// CRC-32C (Castagnoli, reflected polynomial 0x82F63B78), the checksum of iSCSI, ext4
// and LevelDB's log: it catches every burst error up to 32 bits, so a torn or
// bit-flipped journal record is detected. Table-driven; no hardware instruction needed.

#include <cstddef>
#include <cstdint>
#include <span>

namespace aquapool::pools {

// Continues a running checksum: crc32c(b, crc32c(a)) == crc32c(a followed by b).
std::uint32_t crc32c(std::span<const std::byte> bytes, std::uint32_t previous = 0);

}  // namespace aquapool::pools
