# Helpers shared by the rules: the study's targets from the config.


def all_targets():
    """Every final output of the study for the configured objects."""
    return []
