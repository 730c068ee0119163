"""The paper's scenario, `make demo`: see spacerobot_fmu.demo (python -m spacerobot_fmu.demo)."""

from spacerobot_fmu.demo import cli

if __name__ == "__main__":
    cli()
