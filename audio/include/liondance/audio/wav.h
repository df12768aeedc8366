#pragma once
// WAV files through libsndfile: encoded in memory (16-bit PCM), then written
// whole through a temporary file and renamed (atomic_file.h). Only this
// library sees libsndfile's header.

#include <string>

#include "liondance/audio/drums.h"

namespace liondance {

/// The buffer as a WAV file's bytes: RIFF, 16-bit PCM, its rate and
/// channels. The same buffer gives the same bytes. std::runtime_error when
/// libsndfile refuses.
std::string encodeWav(const AudioBuffer& buffer);

/// Writes encodeWav's bytes to `path` through a temporary (writeFileAtomically):
/// a failed write (a full disk) throws std::runtime_error naming `path` and
/// leaves no file under either name.
void saveWav(const std::string& path, const AudioBuffer& buffer);

}  // namespace liondance
