// coverbal::Model: the parts built from the model files (built-in, or the caller's in their place).
#include <coverbal/model.h>

#include <algorithm>
#include <array>
#include <system_error>

#include "common/embedded_data.h"
#include "common/error.h"
#include "common/json_reader.h"
#include "common/read_input.h"
#include "motor/agent.h"
#include "production/face_mixer.h"
#include "production/model_parts.h"
#include "production/motor_dispatch.h"

namespace coverbal {

namespace {

constexpr std::array<std::string_view, 13> kFiles = {"skeleton.json",         "ik/arm.json",
                                                     "motor/mcp.json",        "motor/trajectory.json",
                                                     "murml/vocabulary.json", "murml/handshapes.json",
                                                     "face/channels.json",    "face/visemes.json",
                                                     "face/face.json",        "production/production.json",
                                                     "bml/gestuary.xml",      "bml/targets.json",
                                                     "bml/postures.json"};

bool is_model_file(std::string_view path) {
  return std::find(kFiles.begin(), kFiles.end(), path) != kFiles.end();
}

std::string model_files() {
  std::string out;
  for (const std::string_view f : kFiles) out += (out.empty() ? "" : ", ") + std::string(f);
  return out;
}

}  // namespace

Model::Parts::Parts(const std::function<File(std::string_view)>& file)
    : skeleton([&] {
        const File f = file("skeleton.json");
        return body::Skeleton::from_json(f.text, f.name);
      }()),
      arm([&] {
        const File f = file("ik/arm.json");
        return ik::ArmParameters::from_json(f.text, f.name);
      }()),
      motor([&] {
        const File f = file("motor/mcp.json");
        return motor::MotorParams::from_json(f.text, f.name);
      }()),
      trajectory([&] {
        const File f = file("motor/trajectory.json");
        return motor::TrajectoryParams::from_json(f.text, skeleton, f.name);
      }()),
      vocabulary([&] {
        return murml::Vocabulary::from_json(file("murml/vocabulary.json").text,
                                            file("murml/handshapes.json").text);
      }()),
      body_vocabulary(murml::BodyVocabulary::build(skeleton, vocabulary)),
      face([&] {
        return face::FaceModel::from_json(file("face/channels.json").text, file("face/visemes.json").text,
                                          file("face/face.json").text);
      }()),
      production([&] {
        const File f = file("production/production.json");
        return production::ProductionParams::from_json(f.text, f.name);
      }()),
      gestuary([&] {
        const File f = file("bml/gestuary.xml");
        return bml::Gestuary::from_xml(f.text, f.name, vocabulary);
      }()),
      targets([&] {
        const File f = file("bml/targets.json");
        return bml::Targets::from_json(f.text, f.name);
      }()),
      postures([&] {
        const File f = file("bml/postures.json");
        return bml::Postures::from_json(f.text, skeleton, f.name);
      }()),
      // The avatar the writers and the viewer build is the built-in one (not a model file): so is its torso.
      torso_hull(body::TorsoHull::from_body_json(data::file("avatar/body.json"), skeleton)) {
  for (int j = 0; j < skeleton.size(); ++j) joint_names.push_back(skeleton.name(j));
}

Model::Model(std::unique_ptr<const Parts> parts) : parts_(std::move(parts)) {}
Model::~Model() = default;

std::span<const std::string_view> Model::file_paths() { return kFiles; }

const Model::Parts& Model::parts() const { return *parts_; }
std::span<const std::string> Model::joint_names() const { return parts_->joint_names; }
std::span<const std::string> Model::face_channels() const { return parts_->face.channels(); }

std::shared_ptr<const Model> Model::builtin() {
  static const std::shared_ptr<const Model> model = from_files({});
  return model;
}

std::shared_ptr<const Model> Model::from_files(const std::vector<ModelFile>& files) {
  return build(files, {});
}

std::shared_ptr<const Model> Model::load(const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw Error(folder.string() + ": not a folder");
  std::vector<ModelFile> files;
  for (auto it = fs::recursive_directory_iterator(folder, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const auto extension = it->path().extension();
    if ((extension != ".json" && extension != ".xml") || !it->is_regular_file(ec)) continue;
    const std::string path = it->path().lexically_relative(folder).generic_string();
    const auto embedded = data::embedded_files();
    const bool data_file = std::any_of(embedded.begin(), embedded.end(),
                                       [&](const data::EmbeddedFile& e) { return e.path == path; });
    if (!data_file) {
      throw Error(it->path().string() + ": not a data file of coverbal (the model's are " + model_files() +
                  ")");
    }
    if (!is_model_file(path)) continue;  // the avatar's or the voices': not the model's
    Input in = read_input(it->path(), data::kMaxDataFileBytes);
    if (!in.ok()) throw Error(in.name + ": " + in.message);
    files.push_back({path, std::move(in.bytes)});
  }
  if (ec) throw Error(folder.string() + ": cannot be read: " + ec.message());
  return build(files, folder);
}

std::shared_ptr<const Model> Model::build(const std::vector<ModelFile>& files,
                                          const std::filesystem::path& folder) {
  for (const ModelFile& f : files) {
    if (!is_model_file(f.path)) throw Error(f.path + ": not a model file (they are " + model_files() + ")");
  }
  auto parts = std::make_unique<const Parts>([&](std::string_view path) -> Parts::File {
    for (const ModelFile& f : files) {
      if (f.path == path) return {f.text, folder.empty() ? f.path : (folder / f.path).string()};
    }
    return {data::file(path), std::string(path)};
  });
  // What an engine needs of the body beyond what each file's reader checks — the arm chains and their
  // limits, the eyes, the neck, the jaw's hinge — is checked by building an engine's body parts once, here:
  // a model that loads can drive any number of engines.
  try {
    motor::Agent agent(parts->skeleton, parts->motor, parts->trajectory, parts->arm, &parts->torso_hull);
    production::FaceMixer face(*parts);
    const production::MotorDispatch dispatch(*parts, agent, face);
  } catch (const std::exception& e) {
    const std::string source = folder.empty() ? std::string("the model files") : folder.string();
    throw Error(source + ": this model cannot drive an engine: " + e.what());
  }
  return std::shared_ptr<const Model>(new Model(std::move(parts)));
}

}  // namespace coverbal
