// Checkpoints of a grow segment (docs/design.md section 6.3): the state at
// an intermediate global step, tagged with the segment it belongs to, so
// that a run killed at any point resumes from the last checkpoint and ends
// with the same bytes as an uninterrupted run.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "model/state.hpp"

namespace foldkit {

// What a checkpoint belongs to: the segment's input state (a fingerprint of
// every array and scalar grow reads from it, parameters included) and its
// final global step. A checkpoint is used only when both match.
struct CheckpointTag {
  std::uint64_t source = 0;  // state_fingerprint of the segment's input
  long long to_step = 0;     // the segment's last global step
};

// FNV-1a (64 bit) over the state's arrays (x, X, v, y, contact anchors,
// velocity mask, tets, tet normals, growth mask) and scalars (t, step,
// spacing, normalisation, midplane, parameters), in a fixed order. Equal
// states give equal fingerprints; a state read back from its file gives the
// fingerprint of the state written (the files are lossless).
std::uint64_t state_fingerprint(const State& s);

// Writes `s` with the tag in its field data (checkpoint_source_hi/_lo as two
// exact 32-bit halves, checkpoint_to_step), atomically.
void write_checkpoint(const State& s, const CheckpointTag& tag, const std::string& path);

// The checkpoint at `path` when it exists, is a valid state and carries
// `tag`; std::nullopt when the file does not exist. A file that exists but
// belongs to another segment, or lacks the tag, gives std::nullopt and sets
// `why` (so the caller can say why it starts afresh); an unreadable or
// damaged file throws Error naming it.
std::optional<State> read_checkpoint(const std::string& path, const CheckpointTag& tag,
                                     std::string& why);

}  // namespace foldkit
