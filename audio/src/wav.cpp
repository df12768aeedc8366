// WAV encoding with libsndfile's virtual I/O: the file is built in memory
// (libsndfile seeks back to patch the RIFF sizes when it closes), so the one
// checked writer (writeFileAtomically) puts it on disk.

#include "liondance/audio/wav.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "liondance/base/atomic_file.h"

namespace liondance {

namespace {

/// A growable byte file for SF_VIRTUAL_IO.
struct MemoryFile {
  std::string bytes;
  sf_count_t position = 0;
};

sf_count_t memoryLength(void* user) {
  return static_cast<sf_count_t>(static_cast<MemoryFile*>(user)->bytes.size());
}

sf_count_t memorySeek(sf_count_t offset, int whence, void* user) {
  auto* file = static_cast<MemoryFile*>(user);
  sf_count_t base = 0;
  if (whence == SEEK_CUR) base = file->position;
  if (whence == SEEK_END) base = static_cast<sf_count_t>(file->bytes.size());
  const sf_count_t to = base + offset;
  if (to < 0) return -1;
  file->position = to;
  return to;
}

sf_count_t memoryRead(void* out, sf_count_t count, void* user) {
  auto* file = static_cast<MemoryFile*>(user);
  const auto size = static_cast<sf_count_t>(file->bytes.size());
  const sf_count_t n = std::max<sf_count_t>(0, std::min(count, size - file->position));
  if (n > 0) std::memcpy(out, file->bytes.data() + file->position, static_cast<std::size_t>(n));
  file->position += n;
  return n;
}

sf_count_t memoryWrite(const void* data, sf_count_t count, void* user) {
  auto* file = static_cast<MemoryFile*>(user);
  const auto end = static_cast<std::size_t>(file->position + count);
  if (end > file->bytes.size()) file->bytes.resize(end, '\0');
  std::memcpy(&file->bytes[static_cast<std::size_t>(file->position)], data, static_cast<std::size_t>(count));
  file->position += count;
  return count;
}

sf_count_t memoryTell(void* user) { return static_cast<MemoryFile*>(user)->position; }

}  // namespace

std::string encodeWav(const AudioBuffer& buffer) {
  if (buffer.channels < 1 || buffer.sample_rate < 1)
    throw std::runtime_error("cannot encode a WAV file of " + std::to_string(buffer.channels) +
                             " channel(s) at " + std::to_string(buffer.sample_rate) + " Hz");
  SF_VIRTUAL_IO io{memoryLength, memorySeek, memoryRead, memoryWrite, memoryTell};
  MemoryFile file;
  SF_INFO info{};
  info.samplerate = buffer.sample_rate;
  info.channels = buffer.channels;
  info.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
  SNDFILE* handle = sf_open_virtual(&io, SFM_WRITE, &info, &file);
  if (!handle)
    throw std::runtime_error(std::string("libsndfile cannot start a WAV file: ") + sf_strerror(nullptr));
  const auto close = [](SNDFILE* h) { sf_close(h); };
  std::unique_ptr<SNDFILE, decltype(close)> guard(handle, close);

  // Quantised here, rounding to nearest, so the bytes do not depend on
  // libsndfile's float conversion.
  std::vector<short> pcm(buffer.samples.size());
  for (std::size_t i = 0; i < pcm.size(); ++i) {
    const double v = std::clamp(static_cast<double>(buffer.samples[i]), -1.0, 1.0) * 32767.0;
    pcm[i] = static_cast<short>(std::lround(v));
  }
  const auto frames = static_cast<sf_count_t>(buffer.frames());
  if (sf_writef_short(handle, pcm.data(), frames) != frames)
    throw std::runtime_error(std::string("libsndfile cannot write the samples: ") + sf_strerror(handle));
  // sf_close patches the header's sizes: checked like every write.
  if (sf_close(guard.release()) != 0) throw std::runtime_error("libsndfile cannot finish the WAV file");
  return std::move(file.bytes);
}

void saveWav(const std::string& path, const AudioBuffer& buffer) {
  writeFileAtomically(path, encodeWav(buffer));
}

}  // namespace liondance
