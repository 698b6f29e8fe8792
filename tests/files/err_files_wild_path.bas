' wildcards in the path part of FILES
FILES "s*/x"
