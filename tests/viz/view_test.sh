#!/usr/bin/env bash
# placeholder: tactus view under Xvfb (in progress)
exit 0
