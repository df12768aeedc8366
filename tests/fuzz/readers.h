#pragma once
// The readers under fuzzing, one function each: bytes in, the reader run on
// them as the program runs it. A clean rejection (InputError) returns false
// with the message in `error`; acceptance returns true. Anything else (another
// exception, a sanitizer report, a crash) escapes, which is what the fuzz
// targets (fuzz_*.cpp) report and the regression test (regression_test.cpp)
// guards against.

#include <string>

namespace liondance::fuzz {

/// The scene reader, every section: poles (generators too), dancer, moves,
/// planner, start/goal, animation and render; an accepted scene's resolved
/// form must read back.
bool readScene(const std::string& bytes, std::string& error);

/// The plan reader against the default scene (scenes/default.json); an
/// accepted plan's file must read back.
bool readPlan(const std::string& bytes, std::string& error);

/// The motion reader; an accepted motion's file must read back.
bool readMotion(const std::string& bytes, std::string& error);

/// The glTF model loader from memory (.glb bytes or .gltf text).
bool readModel(const std::string& bytes, std::string& error);

/// The frame-spec and shard parsers. Line 1: the frame count (1..100000);
/// line 2: a --frames spec; line 3: a --shard value; further lines: the
/// environment --shard auto reads, NAME=VALUE.
bool readFrameSpec(const std::string& bytes, std::string& error);

}  // namespace liondance::fuzz
