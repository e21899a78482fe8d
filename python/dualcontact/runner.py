"""Running the dualcontact program."""
import os
import shutil
import subprocess
import tempfile

from .results import Result

# Written by `cmake --install` beside this file: where the program went.
_INSTALLED = os.path.join(os.path.dirname(os.path.abspath(__file__)), "_installed_program")


class RunError(RuntimeError):
    """The program refused the scene or its solve failed; .result holds
    whatever it wrote (a summary with the message, the history so far)."""

    def __init__(self, message, result):
        super().__init__(message)
        self.result = result


def executable():
    """The dualcontact program: $DUALCONTACT, the installed one, or PATH's."""
    if os.environ.get("DUALCONTACT"):
        return os.environ["DUALCONTACT"]
    if os.path.exists(_INSTALLED):
        with open(_INSTALLED) as f:
            path = f.read().strip()
        if os.path.exists(path):
            return path
    found = shutil.which("dualcontact")
    if not found:
        raise FileNotFoundError("dualcontact not found: set DUALCONTACT, or put it on PATH")
    return found


def _text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return ", ".join(_text(v) for v in value)
    return str(value)


def mpirun(ranks):
    """mpirun on @p ranks ranks; --oversubscribe only for more ranks than
    cores (with it Open MPI lets a waiting rank yield its core, and every
    exchange then waits on the scheduler)."""
    return ["mpirun", "-np", str(ranks)] + (["--oversubscribe"] if ranks > (os.cpu_count() or 1) else [])


def run(scene, settings=None, output=None, ranks=1, quiet=True, check=True, extra=(), on_line=None):
    """Run the scene file @p scene with the {"Section/Entry": value} overrides
    @p settings (lists become comma-separated) into @p output (a fresh
    temporary directory if None) on @p ranks MPI ranks. Returns a Result.
    With @p check, a run that does not converge or is refused raises
    RunError; without, the Result carries the exit status. @p on_line, if
    given, is called with each screen line as the run prints it (a long
    run's progress); else the screen is shown unless @p quiet."""
    output = output or tempfile.mkdtemp(prefix="dualcontact_")
    command = [executable(), "--output", output]
    for key, value in (settings or {}).items():
        command += ["--set", f"{key}={_text(value)}"]
    command += list(extra) + [scene]
    if ranks > 1:
        command = mpirun(ranks) + command
    with tempfile.TemporaryFile(mode="w+") as errors:
        if on_line:
            with subprocess.Popen(command, stdout=subprocess.PIPE, stderr=errors, text=True) as child:
                for line in child.stdout:
                    on_line(line.rstrip("\n"))
            status = child.returncode
        else:
            status = subprocess.run(command, stdout=subprocess.DEVNULL if quiet else None,
                                    stderr=errors).returncode
        errors.seek(0)
        message = errors.read().strip()
    result = Result(output, status)
    if check and status != 0:
        raise RunError(f"dualcontact exited with status {status}: {message}", result)
    return result


def sweep(scene, quantity, values, settings=None, **options):
    """One run of @p scene through the load @p quantity ("depth", "force",
    "longitudinal creepage", ...) at each of @p values ('free' for free
    rolling), each point from the last; the Result's .sweep has a row each."""
    settings = dict(settings or {})
    settings["Loading/Sweep/Quantity"] = quantity
    settings["Loading/Sweep/Values"] = list(values)
    return run(scene, settings, **options)
