// spheremap's prefiltered outputs (issue 23, env/prefilter.h): the GGX
// radiance chain, the irradiance map's filter, the spherical harmonics file
// and the DFG table. Private to spheremap.cpp.
#pragma once

#include "texkit/env/prefilter.h"
#include "texkit/imaging/color.h"
#include "texkit/io/outputs.h"
#include "texkit/io/imageio.h"
#include "texkit/ops/spheremap.h"
#include "texkit/sys/progress.h"

#include <memory>

namespace texkit {

// --prefilter, --sh and --dfg-table on their own (UsageError).
// A GPU texture (KTX2, DDS) of a map: --encode given and taken by its
// container, and levels to hold (--mip or --prefilter ggx).
void check_gpu_map(const SpheremapOptions& o);
// Its pixel type (float for bc6h and HDR ASTC, else 8-bit codes), and the
// blocks a writer of that type takes.
TypeDesc gpu_map_type(const SpheremapOptions& o);
void set_gpu_blocks(const SpheremapOptions& o, TypeDesc type, TextureWriteOptions& wo);

void check_prefilter_options(const SpheremapOptions& o);

// --dfg-table N -o FILE: the whole run (no environment is read).
void run_dfg_table(const SpheremapOptions& o, const Log& log);

// What --prefilter and --sh need of the environment: its cells.
std::unique_ptr<SphereCells> prefilter_cells(const SpheremapOptions& o, const EnvironmentMap& env);

// --sh FILE: the coefficients as texkit:sh in attrs, and FILE into out.
void write_sh(const SpheremapOptions& o, const SphereCells& cells, RunOutputs& out, ParamValueList& attrs);

// --prefilter ggx: level 0 the mirror (co as it is), level k at
// ggx_chain_roughness's roughness, each a level of one tiled texture (six for a %
// pattern), into out's temporaries; the caller commits.
// env is let go once level 0 and the cells are made (cells: made here
// when null).
void write_ggx_chain(const SpheremapOptions& o, const ColorConfig& config, std::unique_ptr<EnvironmentMap> env,
                     std::unique_ptr<SphereCells> cells, const EnvConvertOptions& co, TypeDesc type,
                     const std::string& colorspace, ParamValueList attrs, RunOutputs& out, const Log& log);

}  // namespace texkit
