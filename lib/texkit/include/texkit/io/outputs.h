// A run's outputs, decided once (issue 22). What every tool settled in
// several places before, one object holds: the files its outputs name (a %
// pattern stands for six cube faces, files_of_name), the inputs they are made
// from (never overwritten, and what -u and the depfile look at), the depfile
// and the provenance that -u compares.
//
// A writer is handed a temporary for each file (open: in the file's folder,
// or the spool of standard output, atomic.h); commit() writes the depfile
// and renames every temporary into place, and a run that throws first leaves
// none of them: every asset of a run, or none.
//
//   RunOutputs out(files_of_name(o.output), o.common.depfile);
//   out.set_inputs(scene_files(scene));                  // refuses -o INPUT
//   out.set_provenance(Provenance{...});
//   if (out.up_to_date(o.common.update)) return;        // -u
//   write_flat(out.open(o.output).temp_path(), ...);
//   out.commit();
#pragma once

#include "texkit/io/provenance.h"
#include "texkit/sys/atomic.h"

#include <memory>
#include <string>
#include <vector>

namespace texkit {

class RunOutputs {
public:
    RunOutputs() = default;
    RunOutputs(std::vector<std::string> files, std::string depfile);

    // The inputs, and a check that no output (nor the depfile) is one of
    // them or collides with another: refuse_overwriting_inputs.
    void set_inputs(std::vector<std::string> inputs);
    // What -u compares, and the file that records it: "" each of files()
    // (mipgen's level images and contact sheet record none: they need only
    // exist beside the texture that does).
    void set_provenance(Provenance p, std::string recorded_in = "") {
        prov_ = std::move(p);
        recorded_in_ = std::move(recorded_in);
    }

    const std::vector<std::string>& files() const { return files_; }
    const std::vector<std::string>& inputs() const { return inputs_; }
    const std::string& depfile() const { return depfile_; }
    const Provenance& provenance() const { return prov_; }

    // -u: whether update is set, every file exists beside every input and
    // each that records the provenance carries this one (up_to_date); then
    // their times and the depfile are renewed (mark_up_to_date), and the run
    // stops.
    bool up_to_date(bool update) const;

    // A temporary for path, one of files() or a side output of the run.
    AtomicFile& open(const std::string& path);
    // The depfile (files() its targets), then every temporary renamed into
    // place.
    void commit();

private:
    std::vector<std::string> files_;
    std::string depfile_;
    std::vector<std::string> inputs_;
    Provenance prov_;
    std::string recorded_in_;
    std::vector<std::unique_ptr<AtomicFile>> open_;
};

}  // namespace texkit
