"""The errors of the package wmr."""

import re

# `file:line:col: key: problem`, or `file: --set key: problem` for an override, as the
# validator writes its messages (scenario/load.hpp).
_LOCATED = re.compile(r"^(?P<file>[^:]+?)(?::(?P<line>\d+):(?P<column>\d+))?: "
                      r"(?:--[a-z]+ )?(?P<key>[A-Za-z_][\w.\[\]-]*): ")


class ScenarioError(ValueError):
    """Bad input: a scenario, an override, a plant or controller name, a sweep value.

    The message is the command line's, without its `wmr: ` prefix. When it names a scenario
    and a key, `file` and `key` hold them, and `line` and `column` the place in the scenario's
    text when the message has one; otherwise they are None.
    """

    def __init__(self, message):
        super().__init__(message)
        located = _LOCATED.match(message)
        self.file = located["file"] if located else None
        self.line = int(located["line"]) if located and located["line"] else None
        self.column = int(located["column"]) if located and located["column"] else None
        self.key = located["key"] if located else None
