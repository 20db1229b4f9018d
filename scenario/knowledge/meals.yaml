# Tableware and food each dish needs (thesis Table 1.1b). Object types are those of objects.yaml.
# A person gets one instance of each type over all their dishes; types marked `shared` in
# objects.yaml (muesli box, milk box) are set once per table however many people need them.
# (In the thesis' table the "Soup" label of the Bowl/Spoon rows is lost in the text
# extraction; soup is the only dish without other tableware, so Bowl and Spoon are its.)
dishes:
  muesli: [bowl, spoon, muesli_box, milk_box]
  soup: [bowl, spoon]
  coffee: [cup]
  tea: [cup]
  bread: [plate, butter_knife]
  fish: [plate, fish_knife]
