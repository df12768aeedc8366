#pragma once
// Reading and writing "liondance-motion/1" documents (see the README): one
// writer, motionToText (saveMotion writes its text), and one strict reader,
// motionFromJson (loadMotion reads a file with it).

#include <string>

#include <nlohmann/json.hpp>

#include "liondance/animator/motion.h"

namespace liondance {

/// The document, byte-for-byte the same for the same motion: keys in the
/// contract's order, one frame per line, positions to 1e-5, rotations to 1e-7.
std::string motionToText(const Motion& motion);
/// Writes motionToText through a temporary file (atomic_file.h).
void saveMotion(const std::string& path, const Motion& motion);

/// Parses and checks a motion document: the format version (kMotionFormat;
/// a newer one is refused naming both), the joint and bone lists, finite
/// numbers, the frame count, and no key the version does not define (the
/// nearest known key is suggested). Throws InputError naming `file` and the
/// JSON pointer.
Motion motionFromJson(const nlohmann::json& document, const std::string& file);
/// Reads and checks a motion file (motionFromJson).
Motion loadMotion(const std::string& path);

}  // namespace liondance
