# multibody tests are added here
