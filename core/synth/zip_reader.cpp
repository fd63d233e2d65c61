#include "synth/zip_reader.h"

#include "util/error.h"

#include <zlib.h>

#include <fstream>

namespace sg::synth {

namespace {
constexpr uint32_t kEndOfDirectory = 0x06054b50;
constexpr uint32_t kDirectoryEntry = 0x02014b50;
constexpr uint32_t kLocalHeader = 0x04034b50;

uint16_t le16(const std::vector<uint8_t>& d, size_t at) {
    return uint16_t(d[at] | (d[at + 1] << 8));
}
uint32_t le32(const std::vector<uint8_t>& d, size_t at) {
    return uint32_t(d[at]) | (uint32_t(d[at + 1]) << 8) | (uint32_t(d[at + 2]) << 16) |
           (uint32_t(d[at + 3]) << 24);
}
} // namespace

ZipReader::ZipReader(const std::filesystem::path& path) : name_(path.string()) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw Error(name_, std::filesystem::exists(path) ? "cannot open" : "no such file");
    data_.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    parse_directory();
}

ZipReader ZipReader::from_bytes(std::vector<uint8_t> bytes, std::string name) {
    ZipReader z;
    z.name_ = std::move(name);
    z.data_ = std::move(bytes);
    z.parse_directory();
    return z;
}

void ZipReader::parse_directory() {
    const auto& d = data_;
    if (d.size() < 22) throw Error(name_, "not a ZIP archive (too short)");
    // The end record sits in the last 22 + 65535 (comment) bytes; search backwards for its signature.
    size_t eocd = std::string::npos;
    const size_t stop = d.size() > 22 + 65535 ? d.size() - 22 - 65535 : 0;
    for (size_t i = d.size() - 22 + 1; i-- > stop;)
        if (le32(d, i) == kEndOfDirectory) {
            eocd = i;
            break;
        }
    if (eocd == std::string::npos) throw Error(name_, "not a ZIP archive (no end of central directory)");
    const uint16_t count = le16(d, eocd + 10);
    const uint32_t dir_size = le32(d, eocd + 12);
    const uint32_t dir_offset = le32(d, eocd + 16);
    if (dir_offset == 0xFFFFFFFFu || count == 0xFFFF) throw Error(name_, "ZIP64 archives are not supported");
    if (uint64_t(dir_offset) + dir_size > eocd)
        throw Error(name_, "corrupt ZIP: central directory out of range");
    size_t at = dir_offset;
    for (uint16_t i = 0; i < count; ++i) {
        if (at + 46 > eocd || le32(d, at) != kDirectoryEntry)
            throw Error(name_, "corrupt ZIP: bad central directory entry " + std::to_string(i));
        Entry e;
        e.method = le16(d, at + 10);
        e.crc = le32(d, at + 16);
        e.compressed = le32(d, at + 20);
        e.uncompressed = le32(d, at + 24);
        const uint16_t name_len = le16(d, at + 28), extra_len = le16(d, at + 30),
                       comment_len = le16(d, at + 32);
        e.local_header = le32(d, at + 42);
        if (at + 46 + name_len > eocd) throw Error(name_, "corrupt ZIP: entry name out of range");
        std::string entry_name(reinterpret_cast<const char*>(&d[at + 46]), name_len);
        if (e.local_header + 30 > d.size())
            throw Error(name_, "corrupt ZIP: local header of '" + entry_name + "' out of range");
        entries_[entry_name] = e;
        at += 46 + size_t(name_len) + extra_len + comment_len;
    }
}

std::vector<std::string> ZipReader::entry_names() const {
    std::vector<std::string> names;
    for (const auto& [n, e] : entries_)
        names.push_back(n);
    return names;
}

std::vector<uint8_t> ZipReader::read(const std::string& entry) const {
    const std::string ctx = name_ + "!" + entry;
    auto it = entries_.find(entry);
    if (it == entries_.end()) throw Error(ctx, "no such entry in the archive");
    const Entry& e = it->second;
    const auto& d = data_;
    if (le32(d, e.local_header) != kLocalHeader) throw Error(ctx, "corrupt ZIP: bad local header");
    const size_t start = e.local_header + 30 + le16(d, e.local_header + 26) + le16(d, e.local_header + 28);
    if (start + e.compressed > d.size()) throw Error(ctx, "corrupt ZIP: data runs past the end of the file");
    std::vector<uint8_t> out(e.uncompressed);
    if (e.method == 0) {
        if (e.compressed != e.uncompressed) throw Error(ctx, "corrupt ZIP: stored entry with two sizes");
        std::copy(d.begin() + long(start), d.begin() + long(start + e.compressed), out.begin());
    } else if (e.method == 8) {
        z_stream s{};
        // Negative window bits: raw deflate, as ZIP stores it (no zlib header).
        if (inflateInit2(&s, -MAX_WBITS) != Z_OK) throw Error(ctx, "zlib init failed");
        s.next_in = const_cast<Bytef*>(d.data() + start);
        s.avail_in = uInt(e.compressed);
        s.next_out = out.data();
        s.avail_out = uInt(out.size());
        const int rc = inflate(&s, Z_FINISH);
        const uLong produced = s.total_out;
        inflateEnd(&s);
        if (rc != Z_STREAM_END || produced != e.uncompressed)
            throw Error(ctx, "corrupt ZIP: deflate stream is damaged");
    } else {
        throw Error(ctx, "unsupported ZIP compression method " + std::to_string(e.method));
    }
    const uLong crc = crc32(0L, out.data(), uInt(out.size()));
    if (crc != e.crc) throw Error(ctx, "corrupt ZIP: CRC mismatch");
    return out;
}

std::string ZipReader::read_text(const std::string& entry) const {
    const auto bytes = read(entry);
    return std::string(bytes.begin(), bytes.end());
}

} // namespace sg::synth
