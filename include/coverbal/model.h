// The model an engine performs with: the body (an H-Anim skeleton of 57 joints with its joint limits), the
// arm IK's parameters, the motor programs' and trajectories' constants, the MURML vocabulary placed on that
// body, the face, and the production layer's parameters (synchrony, pauses, strokes). Built once from data
// files, constant afterwards, and shared by any number of engines (Pinocchio's model/data split: the model is
// constant, each engine holds its own per-agent state).
//
//   auto model = coverbal::Model::builtin();                 // the data compiled into the library
//   coverbal::Engine a(model), b(model);                     // two agents, one body
//   auto tall = coverbal::Model::load("my-data");            // my-data/skeleton.json replaces the built-in
//   one
//
// Thread safety: a Model is immutable; any number of threads may use one at once.
#pragma once

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace coverbal {

// A data file's text under its path relative to data/ (e.g. "skeleton.json", "motor/mcp.json").
struct ModelFile {
  std::string path;
  std::string text;
};

class Model {
 public:
  // The files a model is built from, relative to data/: skeleton.json, ik/arm.json, motor/mcp.json,
  // motor/trajectory.json, murml/vocabulary.json, murml/handshapes.json, face/channels.json,
  // face/visemes.json, face/face.json, production/production.json, bml/gestuary.xml (BML's lexemes),
  // bml/targets.json (the scene BML behaviours name), bml/postures.json (postureShift's stances).
  static std::span<const std::string_view> file_paths();

  // The model of the data compiled into the library; the same object on every call (built on the first).
  static std::shared_ptr<const Model> builtin();
  // The built-in files with `files` in place of those of the same paths. Throws coverbal::Error naming the
  // file and the key when a file is malformed, names a joint the skeleton lacks, or is not a model file.
  static std::shared_ptr<const Model> from_files(const std::vector<ModelFile>& files);
  // A folder laid out as data/ (as installed under share/coverbal/data): each model file found there
  // replaces the built-in one; the other files of data/ (the avatar's, the voices') are not the model's and
  // are left alone, and any other .json or .xml file is an error (a misspelt name would otherwise be
  // ignored). Throws coverbal::Error as from_files, or when the folder or a file cannot be read.
  static std::shared_ptr<const Model> load(const std::filesystem::path& folder);

  ~Model();
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;

  // The body's joints (H-Anim names, depth-first, as Engine::joint_rotations orders them) and the face's
  // weight channels (as Engine::face_weights orders them).
  std::span<const std::string> joint_names() const;
  std::span<const std::string> face_channels() const;

  // The parts, for coverbal's own modules (src/production/model_parts.h defines them).
  struct Parts;
  const Parts& parts() const;

 private:
  explicit Model(std::unique_ptr<const Parts> parts);
  static std::shared_ptr<const Model> build(const std::vector<ModelFile>& files,
                                            const std::filesystem::path& folder);
  std::unique_ptr<const Parts> parts_;
};

}  // namespace coverbal
