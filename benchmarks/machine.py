"""The machine a benchmark ran on, for the first JSON line of its output (as the C++
benchmarks' machine_info.hpp): results from different processors are never quoted unnamed."""
import platform
import sys


def cpu_model() -> str:
    """The processor's model name from /proc/cpuinfo ("" where there is none)."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def context(benchmark: str, **extra) -> dict:
    return {"benchmark": benchmark, "context": True, "cpu": cpu_model(), "python": sys.version.split()[0], **extra}
