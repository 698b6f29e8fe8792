Dim Integer count
COUNT = 3
print Count; " "; cOuNt
