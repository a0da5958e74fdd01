#include "common/util/staging_manifest.h"

#include <sys/random.h>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <set>
#include <stdexcept>

namespace rastray {

namespace {

constexpr uint64_t kP1 = 0x9E3779B185EBCA87ull, kP2 = 0xC2B2AE3D27D4EB4Full, kP3 = 0x165667B19E3779F9ull,
                   kP4 = 0x85EBCA77C2B2AE63ull, kP5 = 0x27D4EB2F165667C5ull;

uint64_t rotl(uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }
uint64_t mix(uint64_t lane, uint64_t word) { return rotl(lane + word * kP2, 31) * kP1; }
uint64_t read64(const unsigned char* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);  // little-endian hosts (x86-64, arm64): the byte order xxHash specifies
  return v;
}
uint32_t read32(const unsigned char* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

const char* kHeader = "rastray staging area 1";

std::string hex(std::string_view bytes) {
  const char* digits = "0123456789abcdef";
  std::string out;
  for (unsigned char c : bytes) {
    out += digits[c >> 4];
    out += digits[c & 15];
  }
  return out;
}

std::optional<std::string> unhex(std::string_view text) {
  if (text.size() % 2) return std::nullopt;
  std::string out;
  for (size_t i = 0; i < text.size(); i += 2) {
    unsigned value = 0;
    auto [end, ec] = std::from_chars(text.data() + i, text.data() + i + 2, value, 16);
    if (ec != std::errc() || end != text.data() + i + 2) return std::nullopt;
    out += char(value);
  }
  return out;
}

// The words of one line, split at single spaces.
std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  for (size_t start = 0;;) {
    size_t space = line.find(' ', start);
    out.push_back(line.substr(start, space - start));
    if (space == std::string_view::npos) return out;
    start = space + 1;
  }
}

bool number(std::string_view text, uint64_t& value, int base = 10) {
  if (text.empty() || (base == 10 && text.size() > 1 && text[0] == '0')) return false;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, base);
  return ec == std::errc() && end == text.data() + text.size();
}

// One "file SIZE INODE HASH NAME-IN-HEX" line.
std::optional<StagedFile> staged_file(const std::vector<std::string_view>& w) {
  StagedFile f;
  std::optional<std::string> name = w.size() == 5 ? unhex(w[4]) : std::nullopt;
  if (!name || !plain_file_name(*name) || !number(w[1], f.size) || !number(w[2], f.ino) || w[3].size() != 16 ||
      !number(w[3], f.hash, 16))
    return std::nullopt;
  f.name = *name;
  return f;
}

}  // namespace

void ContentHash::round(const unsigned char* stripe) {
  for (int i = 0; i < 4; ++i) lanes_[i] = mix(lanes_[i], read64(stripe + 8 * i));
}

void ContentHash::add(const void* data, size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  total_ += size;
  if (tail_size_ > 0) {
    size_t take = std::min(size, sizeof tail_ - tail_size_);
    std::memcpy(tail_ + tail_size_, p, take);
    tail_size_ += take;
    p += take;
    size -= take;
    if (tail_size_ < sizeof tail_) return;
    round(tail_);
    tail_size_ = 0;
  }
  for (; size >= 32; p += 32, size -= 32) round(p);
  std::memcpy(tail_, p, size);
  tail_size_ = size;
}

uint64_t ContentHash::value() const {
  uint64_t h = kP5 + total_;  // fewer than 32 bytes in all: the lanes were never used
  if (total_ >= 32) {
    h = rotl(lanes_[0], 1) + rotl(lanes_[1], 7) + rotl(lanes_[2], 12) + rotl(lanes_[3], 18);
    for (uint64_t lane : lanes_) h = (h ^ mix(0, lane)) * kP1 + kP4;
    h += total_;
  }
  const unsigned char* p = tail_;
  size_t left = tail_size_;
  for (; left >= 8; p += 8, left -= 8) h = rotl(h ^ mix(0, read64(p)), 27) * kP1 + kP4;
  if (left >= 4) {
    h = rotl(h ^ (uint64_t(read32(p)) * kP1), 23) * kP2 + kP3;
    p += 4;
    left -= 4;
  }
  for (; left > 0; ++p, --left) h = rotl(h ^ (*p * kP5), 11) * kP1;
  h ^= h >> 33;  // the final avalanche
  h *= kP2;
  h ^= h >> 29;
  h *= kP3;
  return h ^ (h >> 32);
}

uint64_t content_hash(const void* data, size_t size) {
  ContentHash h;
  h.add(data, size);
  return h.value();
}

std::string random_token() {
  unsigned char bits[kTokenDigits / 2];
  size_t got = 0;
  while (got < sizeof bits) {
    ssize_t n = ::getrandom(bits + got, sizeof bits - got, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw std::runtime_error(std::string("no random numbers for a staging folder: ") + std::strerror(errno));
    got += size_t(n);
  }
  return hex(std::string_view(reinterpret_cast<const char*>(bits), sizeof bits));
}

bool is_token(std::string_view text) {
  return text.size() == kTokenDigits && text.find_first_not_of("0123456789abcdef") == std::string_view::npos;
}

bool plain_file_name(std::string_view name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string_view::npos &&
         name.find('\0') == std::string_view::npos;
}

std::string manifest_text(const StagingManifest& m) {
  std::string text = std::string(kHeader) + "\ntoken " + m.token + "\n";
  text += "area " + std::to_string(m.area.dev) + " " + std::to_string(m.area.ino) + "\n";
  text += "folder " + std::to_string(m.folder.dev) + " " + std::to_string(m.folder.ino) + "\n";
  text += "uid " + std::to_string(m.uid) + "\n";
  text += std::string("state ") + (m.committing ? "committing" : "staging") + "\n";
  for (const StagedFile& f : m.files) {
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", (unsigned long long)f.hash);
    text += "file " + std::to_string(f.size) + " " + std::to_string(f.ino) + " " + hash + " " + hex(f.name) + "\n";
  }
  return text;
}

std::optional<StagingManifest> parse_manifest(std::string_view text, std::string& problem) {
  StagingManifest m;
  std::set<std::string> seen, names;
  size_t line_number = 0;
  for (size_t start = 0; start < text.size(); ++line_number) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) return problem = "its manifest is cut short", std::nullopt;
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    if (line_number == 0) {
      if (line != kHeader) return problem = "its manifest is not one this rastray writes", std::nullopt;
      continue;
    }
    std::vector<std::string_view> w = words(line);
    std::string key(w[0]);
    bool ok = false;
    if (key == "token") ok = w.size() == 2 && is_token(w[1]) && (m.token = w[1], true);
    if (key == "area") ok = w.size() == 3 && number(w[1], m.area.dev) && number(w[2], m.area.ino);
    if (key == "folder") ok = w.size() == 3 && number(w[1], m.folder.dev) && number(w[2], m.folder.ino);
    if (key == "uid") ok = w.size() == 2 && number(w[1], m.uid);
    if (key == "state") ok = w.size() == 2 && (w[1] == "staging" || w[1] == "committing");
    if (key == "state" && ok) m.committing = w[1] == "committing";
    if (key == "file") {
      std::optional<StagedFile> f = staged_file(w);
      ok = f && names.insert(f->name).second;
      if (ok) m.files.push_back(*f);
    } else if (ok && !seen.insert(key).second) {
      ok = false;  // a line given twice
    }
    if (!ok) return problem = "line " + std::to_string(line_number + 1) + " of its manifest is wrong", std::nullopt;
  }
  if (seen.size() != 5) return problem = "its manifest lacks a line", std::nullopt;
  if (!m.committing && !m.files.empty())
    return problem = "its manifest lists files but is not committing", std::nullopt;
  return m;
}

}  // namespace rastray
