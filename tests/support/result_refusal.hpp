#pragma once
// What a reader of a damaged result refuses, for the tests of the result readers: the message of
// the ResultFileError a read throws, and whether it names the file and the dataset and says what
// is wrong (docs/results.md, "What the readers check").

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "shard/io/result_file.hpp"

namespace shard::testing {

/// Runs `read` and returns the message of the ResultFileError it throws ("" if none).
template <class Read>
std::string refusal(Read&& read) {
  try {
    read();
  } catch (const ResultFileError& error) {
    return error.what();
  }
  return {};
}

/// `message` starts with "FILE: DATASET" and contains `what`.
inline ::testing::AssertionResult names(const std::string& message,
                                        const std::filesystem::path& file,
                                        const std::string& dataset, const std::string& what) {
  if (message.empty()) return ::testing::AssertionFailure() << "nothing was refused";
  if (message.rfind(file.string() + ": " + dataset, 0) != 0)
    return ::testing::AssertionFailure()
           << "'" << message << "' does not start with the file " << file << " and " << dataset;
  if (message.find(what) == std::string::npos)
    return ::testing::AssertionFailure() << "'" << message << "' does not say '" << what << "'";
  return ::testing::AssertionSuccess();
}

}  // namespace shard::testing
