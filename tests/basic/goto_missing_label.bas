GOTO nowhere
