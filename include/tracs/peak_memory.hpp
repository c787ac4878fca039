// The process's peak memory, for the metrics of a run (SPEC §2 lists none; users sizing a
// machine for 20,000 robots ask for it).
#pragma once

namespace tracs {

// Peak resident set size of this process so far, in MiB (getrusage ru_maxrss), 0 when the
// system does not say. A forked child starts from its parent's figure.
double peak_rss_mb();

}  // namespace tracs
