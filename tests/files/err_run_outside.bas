' RUN of a name that reaches out of the drives: the link is refused
RUN "escape.bas"
