from helicalc.cli import run

if __name__ == "__main__":  # not again in a batch's worker processes (spawned: they import this module)
    run()
