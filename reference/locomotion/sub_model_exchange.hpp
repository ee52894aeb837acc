/// @file
/// The seven identifications of learn_locomotion split between ranks (`mpirun -np P locoid
/// learn`, docs/scale.md): which rank identifies which sub-model, and how an identified sub-model
/// (or the error that stopped it) reaches every rank through the Communicator.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "reference/ident/communicator.hpp"
#include "reference/locomotion/locomotion_model.hpp"

namespace locoid {

/// A sub-model as doubles (its matrices with their shapes, x0, singular values, block rows,
/// status and message, characters one a double), and back: decode(encode(m)) == m exactly.
/// decode throws std::logic_error on values that encode did not make (a bug in locoid).
std::vector<double> encode_sub_model(const SubModel& model);
SubModel decode_sub_model(std::span<const double> values);

/// What one rank made of one sub-model: the model, or the message of the exception that stopped
/// its identification.
struct SubModelOutcome {
  std::optional<SubModel> model;
  std::string error;
};

/// `owner`'s outcome on every rank (the others pass an empty one): the model, or
/// std::invalid_argument(error) thrown on every rank, so that all fail as one process would.
SubModel share_sub_model(Communicator& comm, int owner, const SubModelOutcome& outcome);

}  // namespace locoid
