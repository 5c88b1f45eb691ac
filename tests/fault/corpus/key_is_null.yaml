~: prism
