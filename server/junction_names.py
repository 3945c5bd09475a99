"""Short junction names for replies: on real maps a light's SUMO id runs to 166 characters
(clusters in ingolstadt21), which a model pays for at every mention."""

from __future__ import annotations

import re
from collections.abc import Sequence

SHORT = 12  # characters: an id this short is its own name
PLAIN = re.compile(r"^[A-Za-z0-9_.#-]+$")


class JunctionNames:
    """Each junction's name in replies: its SUMO id when short and plain, otherwise
    ``L<k>`` with k its 1-based position in the network's order of lights (stable for a
    network). Either is accepted wherever a junction is named."""

    def __init__(self, ids: Sequence[str]):
        keep = {jid for jid in ids if len(jid) <= SHORT and PLAIN.match(jid)}
        self.name: dict[str, str] = {}
        for k, jid in enumerate(ids, 1):
            alias = jid if jid in keep else f"L{k}"
            while alias != jid and alias in keep:  # a light whose own id is "L<k>"
                alias += "x"
            self.name[jid] = alias
        self.sumo_id: dict[str, str] = {alias: jid for jid, alias in self.name.items()}

    def resolve(self, given: str) -> str | None:
        """The SUMO id named by ``given`` (a name or a SUMO id), or None."""
        if given in self.name:
            return given
        return self.sumo_id.get(given)

    def aliased(self) -> dict[str, str]:
        """Name -> SUMO id, for the junctions whose name is not their id."""
        return {alias: jid for jid, alias in self.name.items() if alias != jid}
