#include "liondance/farm/frame_spec.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>

#include "liondance/base/input_error.h"

namespace liondance {

namespace {

constexpr std::int64_t kMaxIndex = 100000000;  // frames; far beyond any motion

/// A decimal integer of 1..9 digits at `text[pos]`; advances `pos`.
bool readNumber(const std::string& text, std::size_t& pos, std::int64_t& out) {
  const std::size_t begin = pos;
  while (pos < text.size() && text[pos] >= '0' && text[pos] <= '9' && pos - begin < 10) ++pos;
  if (pos == begin || pos - begin > 9) return false;
  out = std::strtoll(text.substr(begin, pos - begin).c_str(), nullptr, 10);
  return true;
}

[[noreturn]] void failSpec(const std::string& setting, const std::string& spec, const std::string& item,
                           const std::string& why) {
  const std::string where = item == spec ? "\"" + spec + "\"" : "\"" + spec + "\" (at \"" + item + "\")";
  throw InputError::setting(setting, where + ": " + why);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(separator, begin);
    out.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return out;
    begin = end + 1;
  }
}

}  // namespace

std::vector<int> parseFrameSpec(const std::string& spec, int frame_count, const std::string& setting) {
  const std::int64_t last = frame_count - 1;
  auto fail = [&](const std::string& item, const std::string& why) { failSpec(setting, spec, item, why); };
  if (spec.empty()) fail(spec, "is empty");
  std::vector<int> frames;
  for (const std::string& item : split(spec, ',')) {
    if (item.empty()) fail(item, "has an empty item (two commas, or one at an end)");
    std::size_t pos = 0;
    std::int64_t a = 0, b = 0, step = 1;
    if (!readNumber(item, pos, a))
      fail(item, "must be frame numbers: N, A-B, A-BxSTEP or A:B, comma-separated (indices from 0)");
    bool clamp = false;
    if (pos == item.size()) {
      b = a;
    } else if (item[pos] == '-') {
      ++pos;
      if (!readNumber(item, pos, b)) fail(item, "a range A-B needs a last frame B");
      if (pos < item.size() && item[pos] == 'x') {
        ++pos;
        if (!readNumber(item, pos, step)) fail(item, "a step (A-BxSTEP) must be a number");
        if (step < 1) fail(item, "the step must be at least 1");
      } else if (pos < item.size() && item[pos] == ':') {
        fail(item, "OpenCue's interleave A-B:N is not supported; use A-BxN for every N-th frame");
      }
      if (pos != item.size()) fail(item, "unexpected \"" + item.substr(pos) + "\"");
      if (b < a)
        fail(item, "the range runs backwards (" + std::to_string(a) + " > " + std::to_string(b) + ")");
    } else if (item[pos] == ':') {
      ++pos;
      if (!readNumber(item, pos, b) || pos != item.size()) fail(item, "must be FIRST:LAST");
      if (b < a) fail(item, "the last frame is before the first");
      clamp = true;
    } else {
      fail(item, "unexpected \"" + item.substr(pos) + "\"; use N, A-B, A-BxSTEP or A:B");
    }
    if (a > last)
      fail(item, "frame " + std::to_string(a) + " is past the last frame (" + std::to_string(last) + ")");
    if (b > last) {
      if (!clamp)
        fail(item, "frame " + std::to_string(b) + " is past the last frame (" + std::to_string(last) + ")");
      b = last;
    }
    for (std::int64_t f = a; f <= b && f <= kMaxIndex; f += step) frames.push_back(static_cast<int>(f));
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

Shard parseShard(const std::string& text, const std::function<const char*(const char*)>& getenv,
                 const std::string& setting) {
  auto number = [&](const std::string& value, const std::string& name, std::int64_t& out) {
    std::size_t pos = 0;
    if (!readNumber(value, pos, out) || pos != value.size())
      throw InputError::setting(setting, name + " must be a whole number, not \"" + value + "\"");
  };
  Shard shard;
  std::int64_t index = 0, count = 1;
  if (text == "auto") {
    const char* id = getenv("SLURM_ARRAY_TASK_ID");
    const char* completion = getenv("JOB_COMPLETION_INDEX");
    if (id && *id) {
      const char* min = getenv("SLURM_ARRAY_TASK_MIN");
      const char* max = getenv("SLURM_ARRAY_TASK_MAX");
      const char* n = getenv("SLURM_ARRAY_TASK_COUNT");
      const char* step = getenv("SLURM_ARRAY_TASK_STEP");
      if (!min || !n)
        throw InputError::setting(setting,
                                  "auto: SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_MIN or "
                                  "SLURM_ARRAY_TASK_COUNT is not");
      std::int64_t task = 0, lo = 0, hi = 0, s = 1;
      number(id, "SLURM_ARRAY_TASK_ID", task);
      number(min, "SLURM_ARRAY_TASK_MIN", lo);
      number(n, "SLURM_ARRAY_TASK_COUNT", count);
      if (step && *step) number(step, "SLURM_ARRAY_TASK_STEP", s);
      if (s != 1)
        throw InputError::setting(
            setting, "auto: the Slurm array has a step (SLURM_ARRAY_TASK_STEP=" + std::to_string(s) +
                         "), so its task ids do not number the shards; number the tasks 0-" +
                         std::to_string(count - 1) + " or give the shard as I/N");
      if (max && *max) {
        number(max, "SLURM_ARRAY_TASK_MAX", hi);
        if (hi - lo + 1 != count)
          throw InputError::setting(setting,
                                    "auto: the Slurm array has gaps (ids " + std::to_string(lo) + ".." +
                                        std::to_string(hi) + " for " + std::to_string(count) +
                                        " tasks), so some shards would never run; give the shard as I/N");
      }
      index = task - lo;
      shard.source = "Slurm job array: SLURM_ARRAY_TASK_ID " + std::to_string(task) +
                     " - SLURM_ARRAY_TASK_MIN " + std::to_string(lo) + " of SLURM_ARRAY_TASK_COUNT " +
                     std::to_string(count);
    } else if (completion && *completion) {
      const char* n = getenv("LIONDANCE_SHARD_COUNT");
      if (!n || !*n)
        throw InputError::setting(setting,
                                  "auto: JOB_COMPLETION_INDEX is set (a Kubernetes Indexed Job) but "
                                  "LIONDANCE_SHARD_COUNT is not: set it to the Job's completions");
      number(completion, "JOB_COMPLETION_INDEX", index);
      number(n, "LIONDANCE_SHARD_COUNT", count);
      shard.source = "Kubernetes Indexed Job: JOB_COMPLETION_INDEX " + std::to_string(index) +
                     " of LIONDANCE_SHARD_COUNT " + std::to_string(count);
    } else {
      throw InputError::setting(setting,
                                "auto: neither a Slurm job array (SLURM_ARRAY_TASK_ID) nor a Kubernetes "
                                "Indexed Job (JOB_COMPLETION_INDEX) is in the environment");
    }
  } else {
    const std::size_t slash = text.find('/');
    if (slash == std::string::npos)
      throw InputError::setting(setting,
                                "must be I/N (shard I of N, I from 0) or auto, not \"" + text + "\"");
    number(text.substr(0, slash), "I", index);
    number(text.substr(slash + 1), "N", count);
  }
  if (count < 1 || count > 100000)
    throw InputError::setting(setting, "the shard count must be 1..100000, not " + std::to_string(count));
  if (index < 0 || index >= count)
    throw InputError::setting(setting, "shard " + std::to_string(index) + " does not exist among " +
                                           std::to_string(count) + " (I runs from 0 to N-1)");
  shard.index = static_cast<int>(index);
  shard.count = static_cast<int>(count);
  return shard;
}

std::vector<int> shardFrames(const std::vector<int>& selected, const Shard& shard) {
  std::vector<int> out;
  for (std::size_t i = static_cast<std::size_t>(shard.index); i < selected.size();
       i += static_cast<std::size_t>(shard.count))
    out.push_back(selected[i]);
  return out;
}

std::vector<int> selectFrames(const std::string& spec, int frame_count, const Shard& shard) {
  std::vector<int> selected;
  if (spec.empty()) {
    for (int f = 0; f < frame_count; ++f) selected.push_back(f);
  } else {
    selected = parseFrameSpec(spec, frame_count);
  }
  return shardFrames(selected, shard);
}

}  // namespace liondance
