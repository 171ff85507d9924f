// placeholder: filled by the scene-generator work
