"""The paper's scenario, `make demo`: see spacerobot_fmu.paper.demo
(python -m spacerobot_fmu.paper.demo)."""

from spacerobot_fmu.paper.demo import cli

if __name__ == "__main__":
    cli()
