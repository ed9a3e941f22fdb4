#pragma once
// --png DIR: the four stepfield pictures of one input (built only with the viz module).
#include "stepfield_job.h"

#include <string>

namespace pcl_terrain::apps {

/// Writes DIR/<name>.heightfield.png, .edges.png, .accumulator.png and .blocks.png (those the
/// pipeline got far enough for; none without a heightfield) atomically, records them and their
/// times [ms] in o.pngs and o.png_ms. Returns false with the reason in error when a picture could
/// not be drawn or written.
bool writeStepfieldPngs(StepfieldOutcome& o, const StepfieldJob& job, const std::string& dir,
                        const std::string& name, std::string& error);

}  // namespace pcl_terrain::apps
