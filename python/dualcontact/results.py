"""What a run leaves in its output directory, read as Python values."""
import csv
import json
import os


def flatten(summary):
    """summary.json's sections as one dict: every key is unique over all
    sections; "units" ({key: unit}) and "warnings" stay as they are."""
    flat = {}
    for name, value in summary.items():
        if name == "units":
            flat[name] = value
        elif isinstance(value, dict):
            for key, leaf in value.items():
                if key in flat:
                    raise ValueError(f"summary key {key!r} appears in two sections")
                flat[key] = leaf
        else:
            flat[name] = value
    return flat


def load_summary(path):
    """summary.json at @p path (or in the directory @p path) as one flat dict."""
    if os.path.isdir(path):
        path = os.path.join(path, "summary.json")
    with open(path) as f:
        return flatten(json.load(f))


def warning_messages(summary):
    """The warnings' messages (also of an old flat summary whose warnings are strings)."""
    return [w["message"] if isinstance(w, dict) else w for w in summary.get("warnings", [])]


def _value(text):
    if text == "":
        return None
    try:
        return float(text)
    except ValueError:
        return text


def scene_entries(path):
    """The entries a scene file sets, as {"Section/Entry": "value"} (the
    values as written; subsections joined by '/', comments dropped)."""
    entries, sections = {}, []
    with open(path) as f:
        for line in f:
            words = line.split("#", 1)[0].strip().split(None, 1)
            if not words:
                continue
            if words[0] == "subsection":
                sections.append(words[1].strip())
            elif words[0] == "end" and sections:
                sections.pop()
            elif words[0] == "set" and len(words) == 2:
                name, _, value = words[1].partition("=")
                entries["/".join(sections + [name.strip()])] = value.strip()
    return entries


def read_table(path):
    """A CSV the program wrote (history.csv, sweep.csv, profiles): a dict per
    row, numbers as floats, an empty cell as None."""
    with open(path) as f:
        return [{key: _value(text) for key, text in row.items()} for row in csv.DictReader(f)]


class Result:
    """One run's output directory: its summary, history and sweep table."""

    def __init__(self, directory, status=0):
        self.directory = directory
        self.status = status  # the exit status (README: 0 converged, 3 not converged, ...)

    def file(self, name):
        return os.path.join(self.directory, name)

    def table(self, name):
        """One of the CSV files it wrote (profile_final.csv, surface_points.csv, ...)."""
        return read_table(self.file(name))

    @property
    def summary(self):
        return load_summary(self.file("summary.json"))

    @property
    def history(self):
        return read_table(self.file("history.csv"))

    @property
    def sweep(self):
        """sweep.csv's rows; empty for a run that swept nothing."""
        path = self.file("sweep.csv")
        return read_table(path) if os.path.exists(path) else []

    @property
    def converged(self):
        return bool(self.summary.get("converged"))
