#pragma once
// Minimal read-only ZIP archive reader (stored and deflated entries), enough for Sweet Home 3D
// .sh3f furniture libraries. Reads the central directory once and inflates entries on demand.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sg::synth {

class ZipReader {
  public:
    // Throws sg::Error naming the file when it is missing or not a readable ZIP.
    explicit ZipReader(const std::filesystem::path& path);
    static ZipReader from_bytes(std::vector<uint8_t> bytes, std::string name);

    [[nodiscard]] const std::string& name() const { return name_; }
    [[nodiscard]] bool contains(const std::string& entry) const { return entries_.count(entry) > 0; }
    // Entry names in archive-sorted order (std::map: deterministic).
    [[nodiscard]] std::vector<std::string> entry_names() const;
    // The uncompressed content; throws on a missing entry, an unknown method or a CRC mismatch.
    [[nodiscard]] std::vector<uint8_t> read(const std::string& entry) const;
    [[nodiscard]] std::string read_text(const std::string& entry) const;

  private:
    struct Entry {
        uint16_t method = 0;
        uint32_t crc = 0;
        uint64_t compressed = 0;
        uint64_t uncompressed = 0;
        uint64_t local_header = 0;
    };
    ZipReader() = default;
    void parse_directory();

    std::string name_;
    std::vector<uint8_t> data_;
    std::map<std::string, Entry> entries_;
};

} // namespace sg::synth
