# Sphinx configuration of the SEAICE manual: doc/*.rst, in the layout of LAMMPS's own pages.
#   sphinx-build -W -b html doc build/doc/html      (tools/test.sh does, warnings as errors)
# References to LAMMPS's own pages (:doc:`fix <fix>`) point into the LAMMPS manual online.
import os

from pygments.lexers.shell import BashLexer

project = "SEAICE"
author = "the SEAICE authors"
copyright = "the SEAICE authors; GPL v2, as LAMMPS"
root_doc = "index"
exclude_patterns = ["_build"]
html_theme = "classic"
html_title = "SEAICE manual"
html_static_path = []
LAMMPS_MANUAL = "https://docs.lammps.org/"
here = os.path.dirname(os.path.abspath(__file__))
OWN = {os.path.splitext(f)[0] for f in os.listdir(here) if f.endswith(".rst")}


def lammps_page(app, env, node, contnode):
    """A :doc: reference to a page that is not SEAICE's: LAMMPS's page of that name."""
    from docutils import nodes
    if node.get("reftype") != "doc" or node["reftarget"] in OWN:
        return None
    ref = nodes.reference("", "", internal=False,
                          refuri=LAMMPS_MANUAL + node["reftarget"] + ".html")
    ref.append(contnode)
    return ref


def setup(app):
    app.add_lexer("LAMMPS", BashLexer)  # comments and words, close enough to LAMMPS input
    app.connect("missing-reference", lammps_page)
