// coverbal vocabulary: the supported MURML vocabulary (locations, directions, curves, hand shapes, aliases,
// posture joints, face controls) as Markdown, from the tables the reader uses; docs/murml.md holds the same.
#include <iostream>

#include "cli/command.h"
#include "murml/docs.h"
#include "production/model_parts.h"

namespace coverbal::cli {
namespace {

const Register reg{{
    .setup =
        [](CLI::App& app) {
          return app.add_subcommand("vocabulary",
                                    "Print the supported MURML vocabulary (Markdown) with its values "
                                    "on the standard body");
        },
    .run =
        [] {
          std::cout << murml::vocabulary_markdown(Model::builtin()->parts().body_vocabulary);
          return kOk;
        },
    .order = 25,
}};

}  // namespace
}  // namespace coverbal::cli
