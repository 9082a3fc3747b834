#pragma once
// What every libFuzzer target of deckwake's readers shares (issue 11, "fuzzed parsers").
//
// Each reader takes a path: a target writes the fuzzer's bytes to a file in its workspace (a folder in
// /dev/shm, so an execution costs no disk write) and reads that file with the real reader, the way the
// command line does. The files a fuzzed input names (a database's tables, an aircraft's mirror base,
// a trial's ship motion) are small fixtures written once, at start-up, into the same workspace.
//
// The contract checked: a reader either returns or throws deckwake::InputError (the user is told what
// is wrong). A crash, a sanitizer report, a leak, a hang, or any other exception escaping a reader is a
// defect, and the target aborts so that libFuzzer keeps the input that caused it.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "engine/core/input_error.h"

namespace deckwake::fuzz {

/// This process's workspace folder (made on first use, removed at exit).
const std::string& Workspace();
/// `name` inside the workspace (sub-folders made as needed).
std::string InWorkspace(const std::string& name);
/// The folder `name` inside the workspace, made if needed.
std::string FolderInWorkspace(const std::string& name);
/// Writes `size` bytes to `path`, replacing it.
void WriteBytes(const std::string& path, const std::uint8_t* data, std::size_t size);
void WriteBytes(const std::string& path, const std::string& bytes);
/// Copies every regular file of the source tree's folder `relative` (e.g. "studies/aircraft") into
/// the workspace folder of the same name; returns that folder.
std::string CopySourceFolder(const std::string& relative);

/// `relative` (e.g. "studies/flights/fuzzed.json") in the workspace, beside copies of the shipped
/// aircraft and ship motions (studies/aircraft, studies/ship_motions, copied once), so that a trial's
/// or a study's relative paths to them resolve as in the source tree.
std::string BesideTheShippedInputs(const std::string& relative);

/// The small test database of tests/support (36 nodes) with its first configuration alone (v50_b0),
/// written once into the workspace: its folder.
const std::string& FixtureDatabase();
/// The same database with fitted spectral filters (`db fit`'s output: fits JSON and coefficient
/// tables), written once: its folder.
const std::string& FixtureFittedDatabase();

/// One file of a fixture (a database's table, say) that the fuzzer's bytes stand in for, one execution
/// at a time: Fuzz() writes the bytes in its place, runs `read` under the contract, and puts the
/// original back, so that every execution starts from the same fixture.
class FixtureFile {
 public:
  explicit FixtureFile(std::string path);
  template <class Read>
  void Fuzz(const std::uint8_t* data, std::size_t size, const char* reader, Read&& read);
  const std::string& path() const { return path_; }

 private:
  std::string path_, original_;
};

/// Writes the fuzzer's bytes to `path` and runs `read` (which reads that file) under the contract.
template <class Read>
void FuzzFile(const std::string& path, const std::uint8_t* data, std::size_t size, const char* reader, Read&& read);

/// Runs `read` under the contract above.
template <class Read>
void ExpectInputErrorsOnly(const char* reader, Read&& read) {
  try {
    read();
  } catch (const InputError&) {
    // The reader refused the input and said why: what it is for.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: an exception other than InputError escaped: %s\n", reader, e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "%s: a non-standard exception escaped\n", reader);
    std::abort();
  }
}

template <class Read>
void FuzzFile(const std::string& path, const std::uint8_t* data, std::size_t size, const char* reader, Read&& read) {
  WriteBytes(path, data, size);
  ExpectInputErrorsOnly(reader, read);
}

template <class Read>
void FixtureFile::Fuzz(const std::uint8_t* data, std::size_t size, const char* reader, Read&& read) {
  FuzzFile(path_, data, size, reader, read);
  WriteBytes(path_, original_);
}

}  // namespace deckwake::fuzz
