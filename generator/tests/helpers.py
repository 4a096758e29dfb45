import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FLEXIBLE_TREE = os.path.join(ROOT, "tests", "data", "models", "generated", "flexible_tree.yaml")
FREE_FLOATING_TREE = os.path.join(ROOT, "tests", "data", "models", "generated", "free_floating_tree.yaml")
FLEXIBLE_CHAIN = os.path.join(ROOT, "tests", "data", "models", "generated", "flexible_chain.yaml")
DOUBLE_PENDULUM = os.path.join(ROOT, "models", "double_pendulum.yaml")
KANE_BEAM = os.path.join(ROOT, "models", "kane_beam.yaml")


def export_tool():
    """kanegen-export from $KANEGEN_EXPORT (ctest sets it) or a build directory; None if absent."""
    from kanegen_gen.export import find_export_tool
    try:
        return find_export_tool()
    except FileNotFoundError:
        return None


def have_tool():
    t = export_tool()
    return t is not None and os.access(t, os.X_OK)
