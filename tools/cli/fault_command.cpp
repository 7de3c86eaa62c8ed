// `groundcell fault KIND SERVICE`: one fault into the running mesh, by hand (docs/faults.md).
#include <cstdio>

#include "commands.hpp"
#include "fault_injection.hpp"
#include "groundcell/clock.hpp"
#include "groundcell/error.hpp"

namespace groundcell::cli {

int Fault(const FaultOptions& o) {
  try {
    FaultInjector inject(o.where.run_dir);
    if (o.kind == "kill") {
      const InjectedFault f = inject.Kill(o.service);
      std::printf("killed %s (pid %d)\n", o.service.c_str(), f.pid);
      if (const auto back = inject.AwaitBack(o.service, f.begin_wall_ns, 20.0)) {
        std::printf("%s is back after %.0f ms\n", o.service.c_str(),
                    static_cast<double>(*back - f.begin_wall_ns) / 1e6);
      } else {
        std::printf("%s is not back after 20 s (see groundcell status)\n", o.service.c_str());
        return 1;
      }
    } else if (o.kind == "stop") {
      const InjectedFault f = inject.Stop(o.service, o.for_s, true);
      std::printf("stopped %s (pid %d) for %.2f s\n", o.service.c_str(), f.pid, o.for_s);
      if (const auto back = inject.AwaitBack(o.service, f.end_wall_ns, 20.0)) {
        std::printf("%s is back %.0f ms after the stop ended\n", o.service.c_str(),
                    static_cast<double>(*back - f.end_wall_ns) / 1e6);
      } else {
        std::printf("%s is not back 20 s after the stop ended (see groundcell status)\n", o.service.c_str());
        return 1;
      }
    } else {
      const InjectedFault f = inject.Delay(o.service, o.kind == "clear" ? 0 : o.delay_ms);
      if (f.delay_ms > 0) {
        std::printf("%s (pid %d): every input is now held %lld ms; `groundcell fault clear %s` ends it\n",
                    o.service.c_str(), f.pid, static_cast<long long>(f.delay_ms), o.service.c_str());
      } else {
        std::printf("%s (pid %d): inputs are no longer delayed\n", o.service.c_str(), f.pid);
      }
    }
    return 0;
  } catch (const Error& e) {
    std::fprintf(stderr, "groundcell fault: %s\n", e.what());
    return 1;
  }
}

}  // namespace groundcell::cli
