#include "mvskel/eval/report/run_report.hpp"

#include "mvskel/core/io/atomic_file.hpp"
#include "mvskel/eval/report/report_csv.hpp"
#include "mvskel/eval/report/report_json.hpp"
#include "mvskel/eval/report/report_markdown.hpp"

namespace mvskel::eval::report {

void write_run_report(const std::filesystem::path& dir, const RunReport& r) {
  write_json(dir / "report.json", to_json(r));
  core::io::write_file_atomic(dir / "pose_joints.csv", pose_joints_csv(r.pose));
  core::io::write_file_atomic(dir / "tracking.csv", tracking_csv(r.tracking));
  core::io::write_file_atomic(dir / "report.md", markdown_report(r));
}

}  // namespace mvskel::eval::report
