"""Instantiates FMUs as an importer does, each on a worker thread with a 256 KiB stack: reads
cases as JSON lines on stdin ({"folder", "description", "guid"}: an unzipped FMU, the FMU whose
modelDescription it has, the GUID to instantiate with) and prints, per case, a JSON line of
whether it instantiated and what it logged. Run in a subprocess: a crash here ends the process
and the test that started it sees how far it got."""

import copy
import json
import sys
import threading

import fmpy
from fmpy import read_model_description

STACK = 256 * 1024
descriptions = {}


def instantiate(case):
    path = case["description"]
    if path not in descriptions:
        descriptions[path] = read_model_description(path)
    md = copy.copy(descriptions[path])
    md.guid = case["guid"]
    messages = []

    def logger(*arguments):
        # FMI 2.0 and 3.0 loggers differ in their arguments; the message is the last.
        messages.append(arguments[-1].decode(errors="replace"))

    result = {}

    def run():
        try:
            fmu = fmpy.instantiate_fmu(case["folder"], md, fmi_type="CoSimulation", logger=logger)
            result["instantiated"] = True
            fmu.freeInstance()
        except Exception as e:
            result["instantiated"] = False
            result["error"] = str(e)

    threading.stack_size(STACK)
    worker = threading.Thread(target=run)
    worker.start()
    worker.join()
    return result | {"messages": messages}


for line in sys.stdin:
    print(json.dumps(instantiate(json.loads(line))), flush=True)
