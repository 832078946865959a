#include "texkit/io/outputs.h"

#include "texkit/sys/depfile.h"
#include "texkit/sys/files.h"

namespace texkit {

RunOutputs::RunOutputs(std::vector<std::string> files, std::string depfile)
    : files_(std::move(files)), depfile_(std::move(depfile)) {}

void RunOutputs::set_inputs(std::vector<std::string> inputs) {
    inputs_ = std::move(inputs);
    std::vector<std::string> targets = files_;
    targets.push_back(depfile_);
    refuse_overwriting_inputs(targets, inputs_);
}

bool RunOutputs::up_to_date(bool update) const {
    if (!update)
        return false;
    for (const std::string& f : files_) {
        const bool records = recorded_in_.empty() || f == recorded_in_;
        if (records ? !texkit::up_to_date(f, inputs_, prov_) : !file_exists(f))
            return false;
    }
    mark_up_to_date(files_, depfile_, inputs_);
    return true;
}

AtomicFile& RunOutputs::open(const std::string& path) {
    open_.push_back(std::make_unique<AtomicFile>(path));
    return *open_.back();
}

void RunOutputs::commit() {
    std::vector<AtomicFile*> files;
    for (const auto& f : open_)
        files.push_back(f.get());
    commit_with_depfile(files, depfile_, files_, inputs_);
}

}  // namespace texkit
